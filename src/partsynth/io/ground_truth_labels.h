#pragma once
/// Ground-truth labels of a collection in the COSEG layout (DIR/<shape>.seg, one raw label per
/// face), named through an optional label-name CSV and numbered consistently across the
/// collection: the truth a co-segmentation's labeling accuracy is measured against (`eval`, the
/// Python module's evaluate()).
#include <filesystem>
#include <string>
#include <vector>

#include "partsynth/core/shape.h"

namespace partsynth {

struct GroundTruthLabels {
  /// Per shape (in the order given) per face: index into `names`, −1 where the .seg says −1.
  std::vector<std::vector<int>> labels;
  /// The true label names in order of first appearance: the raw numbers as text ("1", "2"), or
  /// their names from the CSV.
  std::vector<std::string> names;
};

/// True when `dir` holds .seg files directly (the COSEG layout), false otherwise (e.g. the
/// Princeton benchmark's DIR/<id>/<id>_<k>.seg).
bool is_label_ground_truth_folder(const std::filesystem::path& dir);

/// Read DIR/<shape name>.seg for every shape (read_seg, with the shape's face count) and map each
/// raw label to a collection-wide index by its name: the number itself, or the CSV's name for
/// (shape, raw label) when `label_names_csv` is given.
/// @throws InputError(".seg file", "", "no ground truth for shape X") when a file is missing,
///         InputError(csv, "", "no name for label R of shape X (used by FILE)") for a raw label the
///         CSV does not name, and what read_seg / read_label_csv throw.
GroundTruthLabels read_ground_truth_labels(const std::vector<Shape>& shapes,
                                           const std::filesystem::path& dir,
                                           const std::filesystem::path& label_names_csv = {});

}  // namespace partsynth

#pragma once
/// Scoring individual segmentations against reference (human) segmentations in the Princeton
/// Segmentation Benchmark layout, per shape and per category (the `eval` command's library).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "partsynth/coanalysis/evaluation/segmentation_metrics.h"
#include "partsynth/coanalysis/segmentation/segmentation_store.h"
#include "partsynth/core/shape.h"
#include "partsynth/store/database.h"

namespace partsynth {

struct ShapeSegmentationScore {
  std::string shape;
  std::string category;       ///< psb_category(name), or "all" for non-PSB names
  int segments = 0;           ///< segments of the evaluated segmentation
  int references = 0;         ///< reference segmentations found (0: shape skipped)
  SegmentationScores scores;  ///< average over the references
};

struct CategorySegmentationScore {
  std::string category;
  int shapes = 0;
  SegmentationScores mean;  ///< mean of the per-shape scores
};

struct SegmentationEvaluation {
  std::vector<ShapeSegmentationScore> shapes;         ///< evaluated shapes, input order
  std::vector<CategorySegmentationScore> categories;  ///< sorted by name
  SegmentationScores overall;         ///< mean of the category means (the benchmark's summary)
  SegmentationScores overall_shapes;  ///< mean over all evaluated shapes
  std::vector<std::string> notes;     ///< shapes without references
};

/// Score segmentations[i] of shapes[i] against read_psb_segmentations(gt_folder, shapes[i].name).
/// Shapes without references are skipped with a note. Runs in parallel over shapes.
/// @throws PreconditionError when the sizes differ, UsageError when no shape has references,
/// InputError for a bad .seg file.
SegmentationEvaluation evaluate_segmentations(const std::vector<Shape>& shapes,
                                              const std::vector<std::vector<int>>& segmentations,
                                              const std::filesystem::path& gt_folder);

/// The same for the stored segmentation `key` (default: the database's current one) of every
/// shape of `db`. @throws UsageError as load_segmentations.
SegmentationEvaluation evaluate_stored_segmentations(
    const Database& db, const std::filesystem::path& gt_folder,
    const std::optional<SegmentationKey>& key = {});

}  // namespace partsynth

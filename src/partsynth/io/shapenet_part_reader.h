#pragma once
/// ShapeNet-Part import (Yi et al., "A scalable active framework for region annotation in 3D
/// shape collections"): per-point part labels of ShapeNetCore models, transferred to the faces of
/// the models' meshes (point_label_transfer.h). docs/DATASETS.md shows the layouts.
#include <Eigen/Core>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "partsynth/core/progress.h"
#include "partsynth/io/dataset_collection.h"

namespace partsynth {

/// The labeled points of one model.
struct LabeledPoints {
  Eigen::MatrixXd points;  ///< #P×3
  Eigen::VectorXi labels;  ///< #P raw labels
};

/// Points of a `.pts` file (one "x y z" per line) with the labels of its `.seg` file (one
/// integer per line, as many lines as points). Throws InputError(file, "line N", problem) for a
/// line that is not 3 finite numbers within ±1e12 or a label that is not an integer >= -1, and
/// InputError(seg, "", "has N labels but ... has M points") on a count mismatch.
LabeledPoints read_pts_seg(const std::filesystem::path& pts, const std::filesystem::path& seg);

/// Points of the text layout (shapenetcore_partanno_segmentation_benchmark_v0_normal): one
/// "x y z nx ny nz label" per line. Throws InputError(file, "line N", problem) for a line without
/// its 7 columns ("a point file without labels"), non-finite numbers or a bad label.
LabeledPoints read_point_text(const std::filesystem::path& txt);

struct ShapeNetPartOptions {
  /// The ShapeNetCore tree (v1 or v2) holding the models' meshes.
  std::filesystem::path meshes;
  /// Optional CSV "label,name": default label names ("3", or "<synset>_3" when several synsets
  /// are imported) mapped to names.
  std::filesystem::path names;
  /// Map each point cloud's bounding box onto its mesh's before the transfer.
  bool align_bounding_box = false;
  /// A face whose centroid is farther than this fraction of the mesh's bounding-box diagonal
  /// from every point counts as "far" in the report (a sign of misaligned points).
  double far_fraction = 0.05;
  /// Only these synsets (taxonomy ids); empty = every synset folder found.
  std::set<std::string> taxonomy;
};

/// Read ShapeNet-Part labels under `dir` (the dataset root or one synset folder): either
/// <synset>/points/<model>.pts with <synset>/points_label/<model>.seg, or <synset>/<model>.txt;
/// each model's mesh comes from options.meshes (list_shapenet), its faces get labels by
/// transfer_point_labels. Shapes are named by model id, in (synset, model id) order; family
/// from synsetoffset2category.txt ("Chair\t03001627" lines) when all shapes share a synset and
/// the file names it, else the synset id or the folder name. The report holds the number of
/// faces, the ambiguous and far faces and their fractions, overall and per shape.
/// Throws UsageError when options.meshes is empty; InputError naming the file for a point file
/// without labels, a model without a mesh ("no ShapeNetCore mesh for model X of synset Y under
/// M"), a bad names CSV, and a folder without point files.
DatasetCollection read_shapenet_part(const std::filesystem::path& dir,
                                     const ShapeNetPartOptions& options,
                                     Progress* progress = nullptr);

/// How many models read_shapenet_part would read (for progress counts).
int count_shapenet_part(const std::filesystem::path& dir);

}  // namespace partsynth

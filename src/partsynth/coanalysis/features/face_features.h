#pragma once
/// Per-face features of one shape (thesis §3.1.1, §4.2.1, §5.2): the input of segment clustering
/// and refinement. One column per feature; a column is either continuous (a double per face) or
/// categorical (the Shape Context cluster index 0..k-1, §5.2 after Hu et al. 2012).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace partsynth {

/// The features of one shape, #F rows by names.size() columns.
struct FaceFeatures {
  std::vector<std::string>
      names;                    ///< column names: "agd", "gc", "cf", "sdf", "sc", "normal", "base"
  std::vector<int> categories;  ///< per column: 0 = continuous, k > 0 = categorical 0..k-1
  Eigen::MatrixXd values;       ///< #F × names.size(); finite everywhere
  /// Raw Shape Context histograms (#F × bins) before the collection-level quantization; filled
  /// only by compute_shape_features (and when asked to keep them), else empty.
  Eigen::MatrixXf sc_histograms;

  int num_faces() const { return static_cast<int>(values.rows()); }
  int num_features() const { return static_cast<int>(names.size()); }
  /// Column of `name`, or -1.
  int column(const std::string& name) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace partsynth

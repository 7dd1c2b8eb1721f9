#pragma once
/// Faces set aside before features are computed (preparation step 2): degenerate faces (a
/// repeated vertex — often made so by welding — or zero area) and duplicates (the same three
/// vertices as an earlier face, in any order: double-sided faces and copies stacked on each other).
/// They carry no surface of their own; prepare_shape gives each the values of a kept face.
#include <vector>

#include <Eigen/Core>

namespace partsynth {

struct SetAsideFaces {
  std::vector<int> kept;        ///< faces kept, ascending
  std::vector<int> degenerate;  ///< repeated vertex or area <= the threshold, ascending
  std::vector<int> duplicate;   ///< same vertex set as an earlier kept face, ascending
  /// #F: for a duplicate the earlier kept face it repeats, else −1.
  std::vector<int> twin;
};

/// Classify the faces of (V, F). A face is degenerate when two of its indices are equal or its
/// area is at most `rel_area` × the squared bounding-box diagonal of V (1e-14: a face whose
/// corners are collinear to double precision). Duplicates are found among non-degenerate faces
/// by their sorted vertex triple; the first occurrence is kept.
/// Preconditions: F indices in [0, #V).
SetAsideFaces find_set_aside_faces(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   double rel_area = 1e-14);

}  // namespace partsynth

#pragma once
/// Triangle mesh as plain Eigen matrices (libigl convention).
#include <Eigen/Core>

namespace partsynth {

/// A triangle mesh: V is #V by 3 vertex positions, F is #F by 3 zero-based vertex indices,
/// counter-clockwise seen from outside.
struct Mesh {
  Eigen::MatrixXd V;  ///< #V by 3 positions
  Eigen::MatrixXi F;  ///< #F by 3 vertex indices into V

  int num_vertices() const { return static_cast<int>(V.rows()); }
  int num_faces() const { return static_cast<int>(F.rows()); }
};

}  // namespace partsynth

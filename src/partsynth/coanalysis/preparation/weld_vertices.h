#pragma once
/// Welding: vertices closer than a tolerance become one vertex (preparation step 1). Repository
/// models are often polygon soups whose faces do not share vertex indices (every face, group or
/// texture seam has its own copies), so a mesh that looks closed has no connectivity at all.
#include <Eigen/Core>

namespace partsynth {

struct WeldResult {
  Eigen::MatrixXd V;           ///< working vertices: one row per class of welded used vertices
  Eigen::VectorXi vertex_map;  ///< #V of the input: its working vertex, −1 when no face uses it
  int welded = 0;              ///< used input vertices merged into another (used − V.rows())
};

/// Weld the vertices used by `F` that lie within `tolerance` of each other (Euclidean; classes
/// are closed transitively). Exact copies are merged first by sorting the positions, then the
/// distinct positions by union–find over a nanoflann radius search. Every class keeps the
/// position of its lowest-index vertex, and working vertices are numbered in the order of those
/// lowest indices, so a mesh with nothing to weld keeps its vertex order. Vertices used by no
/// face are dropped. `tolerance` <= 0 merges only exactly coincident positions.
/// Preconditions: V is #V by 3 and finite, F indices in [0, #V).
WeldResult weld_vertices(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double tolerance);

/// The welding distance prepare_shape uses: `relative` × the bounding-box diagonal of the used
/// vertices (1e-5 by default: 10 µm on a 1 m chair, well below any modelled detail).
double weld_tolerance(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double relative);

}  // namespace partsynth

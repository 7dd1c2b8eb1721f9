#pragma once
/// The dual graph of a triangle mesh (thesis §2.3, Figure 2.3): one node per face, one edge per
/// pair of faces sharing a mesh edge, with the shared edge's length and the dihedral angle. The
/// input of the individual segmentation (thesis §4.2.2, 3D-NCuts).
#include <vector>

#include <Eigen/Core>

namespace partsynth {

/// One edge of the dual graph: faces f0 < f1 share the mesh edge (v0, v1).
struct DualEdge {
  int f0 = 0, f1 = 0;  ///< the two faces, f0 < f1
  int v0 = 0, v1 = 0;  ///< the shared mesh edge's vertices, v0 < v1
  double length = 0;   ///< length of the shared mesh edge
  /// Angle between the two face normals in [0, π]: 0 for coplanar faces, π/2 across a cube
  /// edge. 0 when either face is degenerate (zero area, no normal).
  double angle = 0;
  /// True when the faces meet in a valley (the surface folds towards its outside normals, as
  /// where a leg meets a seat from below); false for ridges (cube edges) and flat edges.
  bool concave = false;
};

/// The dual graph: edges sorted by (f0, f1, v0, v1).
struct DualGraph {
  int num_faces = 0;
  std::vector<DualEdge> edges;
  /// Per face, the indices into `edges` of its incident edges (#F lists).
  std::vector<std::vector<int>> incident;
};

/// Build the dual graph of (V #V by 3, F #F by 3).
///
/// Adjacency: faces sharing an undirected mesh edge (orientation ignored). A non-manifold edge
/// used by k >= 3 faces connects all k faces pairwise (k(k-1)/2 dual edges), so none of them is
/// isolated and no cycle order has to be chosen. Degenerate mesh edges (repeated vertex index)
/// connect nothing; a face listing the same edge twice is not its own neighbour and is
/// connected once to the other faces of that edge. Two faces
/// sharing two mesh edges (possible only in degenerate meshes) get one dual edge per shared edge.
///
/// Angle and convexity: the normals follow F's winding. When the two faces traverse the shared
/// edge in the same direction (inconsistently oriented neighbours), the second normal is flipped
/// first, so the angle still measures the fold. Concave means the vertex of each face opposite
/// the shared edge lies above (on the normal side of) the other face's plane; edges flatter than
/// 1e-9 rad or next to a degenerate face are neither concave nor bent (angle 0, concave false).
/// @throws PreconditionError on wrong shapes or vertex indices out of range.
DualGraph dual_graph(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Connected components of the dual graph (faces connected through shared edges).
/// @return #F component ids 0..count-1, numbered in order of their first face; `count` is set.
Eigen::VectorXi dual_components(const DualGraph& graph, int* count);

}  // namespace partsynth

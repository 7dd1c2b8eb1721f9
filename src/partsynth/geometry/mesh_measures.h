#pragma once
/// Per-face measures and face connectivity of a triangle mesh (V #V by 3, F #F by 3), used by the
/// shape graph of thesis §4.3.1 (parts as connected face sets, adjacency across mesh edges).
#include <Eigen/Core>

namespace partsynth {

/// Face areas, #F. @throws PreconditionError on wrong shapes or vertex indices out of range.
Eigen::VectorXd face_areas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Unit face normals (right-hand rule on F's winding), #F by 3; zero rows for zero-area faces.
/// @throws PreconditionError on wrong shapes or vertex indices out of range.
Eigen::MatrixXd face_normals(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Face centroids (mean of the 3 corners), #F by 3.
/// @throws PreconditionError on wrong shapes or vertex indices out of range.
Eigen::MatrixXd face_centroids(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Length of the diagonal of the axis-aligned bounding box of V's rows; 0 when V is empty.
/// @throws PreconditionError when V does not have 3 columns.
double bounding_box_diagonal(const Eigen::MatrixXd& V);

/// Connected components of faces, two faces being connected when they share a vertex
/// (union–find over vertices).
struct FaceComponents {
  Eigen::VectorXi component;  ///< #F component ids, numbered 0.. in order of their first face
  int count = 0;              ///< number of components
};

/// Face components over shared vertices (thesis §4.3.1 splits labels into connected regions).
/// @param F  #F by 3, indices >= 0 (the vertex count is taken as max index + 1).
/// @throws PreconditionError on wrong shape or negative indices.
FaceComponents face_components(const Eigen::MatrixXi& F);

/// Neighbours of each face across its edges: entry (f, k) is the face across edge
/// (F(f,k), F(f,(k+1)%3)), or −1 on a boundary edge, a degenerate edge (repeated vertex), or when
/// the only other face using the edge is f itself. Orientation is ignored (an edge matches in
/// either direction), so inconsistently wound neighbours are still adjacent.
/// Manifold edges (2 faces) give a symmetric relation. Non-manifold edges (k >= 3 faces) chain
/// their faces into a cycle in increasing (face, slot) order: each face's entry is the next face
/// around the cycle, so all k faces remain connected for a breadth-first search, but not every
/// pair is a direct neighbour and the relation is not symmetric on such edges.
/// @param F  #F by 3, indices >= 0. @return #F by 3.
/// @throws PreconditionError on wrong shape or negative indices.
Eigen::MatrixXi face_adjacency(const Eigen::MatrixXi& F);

}  // namespace partsynth

#pragma once
/// Binary OBB tree over a set of faces and tree-vs-tree intersection (thesis §4.3.1).
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "partsynth/geometry/obb.h"
#include "partsynth/geometry/triangle_intersection.h"

namespace partsynth {

/// One node of an ObbTree. Inner nodes have two children; leaves hold exactly one face.
struct ObbTreeNode {
  /// PCA OBB of the distinct vertices of the node's faces (nodes of <= 64 faces use the faster
  /// closed-form eigen-solver, pca3_from_covariance_direct).
  Obb box;
  int left = -1;  ///< child node indices, −1 for leaves (right == left + 1 for inner nodes)
  int right = -1;
  int begin = 0;  ///< the node's faces are ObbTree::face_order()[begin, end)
  int end = 0;
  bool is_leaf() const { return left < 0; }
  int num_faces() const { return end - begin; }
};

/// A binary OBB tree over a set of faces of a mesh (thesis §4.3.1).
///
/// Construction: the root is the OBB of all faces; a node is split at the middle of its OBB's
/// longest axis, each face going to the half containing its centroid (centroids on the plane go
/// to the second half), and each child's OBB is recomputed by PCA from its faces' distinct
/// vertices. The thesis creates no child for an empty half; that child would equal its parent,
/// so when all centroids fall on one side this implementation instead splits at the median
/// centroid along the same axis. Hence every inner node has exactly two children, leaves hold one
/// face each, a tree over n faces has 2n − 1 nodes, and recursion always terminates.
///
/// Layout: a flat node array (root = 0; the two children of a node are adjacent, numbered in the
/// order a depth-first build creates them) and one face permutation array the nodes index into.
/// Build cost O(n log n) for balanced splits, no per-node heap allocation. Each node's OBB
/// contains the vertices (hence the triangles) of all faces below it. A built tree is immutable;
/// concurrent queries on it are safe.
class ObbTree {
 public:
  /// Build the tree over the faces `faces` of (V, F) (thesis §4.3.1).
  /// @param V  #V by 3, finite at the used vertices; @param F  #F by 3;
  /// @param faces  face ids in [0, #F), any order; repeats become separate leaves; may be empty
  ///               (then the tree is empty and intersects nothing).
  /// @throws PreconditionError on wrong shapes, face ids or vertex indices out of range, non-finite
  ///         vertices.
  static ObbTree build(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                       const std::vector<int>& faces);
  /// Build over all faces of (V, F). @throws PreconditionError as above.
  static ObbTree build(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

  bool empty() const { return nodes_.empty(); }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_faces() const { return static_cast<int>(face_order_.size()); }
  /// Node i (0 = root). Precondition: 0 <= i < num_nodes().
  const ObbTreeNode& node(int i) const { return nodes_[static_cast<size_t>(i)]; }
  const std::vector<ObbTreeNode>& nodes() const { return nodes_; }
  /// The input face ids permuted so that every node's faces are contiguous.
  const std::vector<int>& face_order() const { return face_order_; }
  /// The face of leaf node i. Precondition: node(i).is_leaf().
  int leaf_face(int i) const { return face_order_[static_cast<size_t>(node(i).begin)]; }
  /// Number of edges on the longest root-to-leaf path (0 for a single face, −1 when empty).
  int depth() const { return depth_; }
  /// Row counts of the V and F the tree was built on (checked by the mesh-taking queries).
  Eigen::Index source_vertex_rows() const { return v_rows_; }
  Eigen::Index source_face_rows() const { return f_rows_; }

 private:
  std::vector<ObbTreeNode> nodes_;
  std::vector<int> face_order_;
  int depth_ = -1;
  Eigen::Index v_rows_ = 0, f_rows_ = 0;
};

/// Call fn(face_a, face_b) for every pair of leaves (one of `a`, one of `b`) reached by the
/// simultaneous descent of thesis §4.3.1 with boxes grown by `margin` (>= 0; see obbs_overlap).
/// Descent order: at each overlapping node pair the node with the larger OBB diameter is split
/// (a's on ties; a leaf is never split) instead of the thesis's "first tree down to its leaves,
/// then the second". Every node's box contains its triangles, so both orders report every pair
/// of faces whose triangles intersect or come within 2·margin of each other; they differ only in
/// which other pairs (whose leaf boxes overlap but triangles do not) appear, and in speed.
/// Pairs are reported once each, in traversal order. Empty trees report nothing.
/// @throws PreconditionError when margin < 0 or not finite.
void for_each_overlapping_leaf_pair(const ObbTree& a, const ObbTree& b, double margin,
                                    const std::function<void(int face_a, int face_b)>& fn);

/// True when a triangle of tree `a` over (V_a, F_a) intersects a triangle of tree `b` over
/// (V_b, F_b) (thesis §4.3.1: OBB-tree descent, then Möller's test on leaf pairs; stops at the
/// first hit). Touching counts (see tri_tri_intersection).
/// @throws PreconditionError when a tree's recorded source row counts differ from the given V/F.
bool trees_intersect(const ObbTree& a, const ObbTree& b, const Eigen::MatrixXd& V_a,
                     const Eigen::MatrixXi& F_a, const Eigen::MatrixXd& V_b,
                     const Eigen::MatrixXi& F_b);

/// Call fn(face_a, face_b, result) for every pair of intersecting triangles (all of them, for the
/// contact center and vectors of thesis §4.3.1 from the intersection points).
/// @throws PreconditionError as trees_intersect.
void for_each_intersecting_face_pair(
    const ObbTree& a, const ObbTree& b, const Eigen::MatrixXd& V_a, const Eigen::MatrixXi& F_a,
    const Eigen::MatrixXd& V_b, const Eigen::MatrixXi& F_b,
    const std::function<void(int face_a, int face_b, const TriTriResult& hit)>& fn);

/// True when some triangle of `a` and some triangle of `b` are at most `gap` (>= 0) apart
/// (min_distance_between_triangles), for parts that nearly touch; stops at the first hit.
/// @throws PreconditionError as trees_intersect, or when gap < 0 or not finite.
bool trees_within_distance(const ObbTree& a, const ObbTree& b, const Eigen::MatrixXd& V_a,
                           const Eigen::MatrixXi& F_a, const Eigen::MatrixXd& V_b,
                           const Eigen::MatrixXi& F_b, double gap);

}  // namespace partsynth

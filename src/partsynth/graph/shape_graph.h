#pragma once
/// The two-level shape graph of thesis §4.3.1: parts with OBBs, adjacency edges with contacts,
/// symmetry edges between same-label parts, and the label (top) level above them.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "partsynth/geometry/obb.h"

namespace partsynth {

/// Contact between two adjacent parts (thesis §4.3.1): from the boundary vertices (shared edges),
/// the triangle–triangle intersection points (separate meshes) or the closest points (near gap).
struct Contact {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< mean of the contact points
  /// Columns: first and second contact vector, then the contact normal (PCA of the contact
  /// points, eigenvalues descending; right-handed).
  Eigen::Matrix3d vectors = Eigen::Matrix3d::Identity();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
  double diameter = 0.0;  ///< diagonal of the points' range in the plane of the first two vectors
  int num_points = 0;
  /// True when the points did not span a plane (fewer than 3, or collinear): the normal then is
  /// the fallback documented in contact_frame.h.
  bool degenerate = false;
  Eigen::Vector3d normal() const { return vectors.col(2); }
};

/// How an adjacency was found.
enum class AdjacencyKind { shared_edges, intersection, near_gap, user };
const char* adjacency_kind_name(AdjacencyKind kind);

/// A bottom-level node: one part.
struct PartNode {
  int label = -1;
  int component = 0;
  std::vector<int> faces;  ///< ascending face indices
  Obb obb;                 ///< PCA box of the part's vertices (variances = PCA eigenvalues)
};

/// An undirected bottom-level adjacency edge between parts of different labels; stored with
/// label(p) < label(q) (the documented orientation of eq. 4.4 and d = c_p − c_q).
struct AdjacencyEdge {
  int p = -1, q = -1;
  AdjacencyKind kind = AdjacencyKind::shared_edges;
  Contact contact;
};

enum class SymmetryKind { translational, reflective, rotational };
const char* symmetry_kind_name(SymmetryKind kind);

/// A symmetry edge between two parts of one label.
struct SymmetryEdge {
  int a = -1, b = -1;  ///< a < b
  SymmetryKind kind = SymmetryKind::reflective;
  double error =
      0.0;  ///< mean distance of transformed sample points to the other part, / shape size
};

/// The shape graph. The top level has one node per label present; enclosure edges are implicit
/// (a part's parent is its label), and top-level adjacency is derived from the bottom level.
struct ShapeGraph {
  std::vector<PartNode> parts;
  std::vector<AdjacencyEdge> adjacency;
  std::vector<SymmetryEdge> symmetry;
  double shape_diagonal = 0.0;     ///< bounding-box diagonal of the shape: the unit of tolerances
  std::vector<std::string> notes;  ///< what was skipped or fell back, and why

  /// Labels present, ascending (the top-level nodes).
  std::vector<int> labels_present() const;
  /// Top-level adjacency: label pairs (a < b) adjacent at the bottom level, ascending.
  std::vector<std::pair<int, int>> label_adjacency() const;
  /// Parts symmetric to `part` (transitively over symmetry edges), including `part` itself.
  std::vector<int> symmetric_group(int part) const;
  /// True when the parts and adjacency edges form one connected graph.
  bool connected() const;
};

}  // namespace partsynth

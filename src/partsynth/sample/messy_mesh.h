#pragma once
/// An editable labelled triangle soup for the messy-collection defects (messy_defects.h):
/// vertices, faces with a label and a component each, and component names. Faces are only ever
/// added, replaced in place or removed with their component, and every new face takes the label
/// of the part it belongs to, so the semantic labels of the clean shape survive every defect.
#include <array>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/shape.h"
#include "partsynth/sample/rng.h"

namespace partsynth::sample {

struct MessyMesh {
  std::vector<Eigen::Vector3d> V;
  std::vector<std::array<int, 3>> F;
  std::vector<int> label;      ///< per face
  std::vector<int> component;  ///< per face
  std::vector<std::string> component_names;
  std::vector<char> removed;  ///< per component: dropped by to_shape

  int num_faces() const { return static_cast<int>(F.size()); }
  int num_components() const { return static_cast<int>(component_names.size()); }
  int add_vertex(const Eigen::Vector3d& p);
  int add_component(const std::string& name);
  void add_face(int a, int b, int c, int face_label, int face_component);
  /// Faces of component `c` (ascending).
  std::vector<int> faces_of(int c) const;
  /// Label of component `c` (of its first face; −1 when it has none).
  int component_label(int c) const;
  /// Area of face f, its unit normal (zero for a degenerate face), its centroid.
  double area(int f) const;
  Eigen::Vector3d normal(int f) const;
  Eigen::Vector3d centroid(int f) const;
  /// Bounding-box diagonal of all vertices.
  double diagonal() const;
};

/// Live components (with faces, not removed) per label, in component order.
std::map<int, std::vector<int>> components_by_label(const MessyMesh& m);
/// The lists of components_by_label with two or more components (labels with repeated parts).
std::vector<std::vector<int>> repeated_label_components(const MessyMesh& m);
/// The live components with at least `min_faces` faces, each kept with probability `p` (one
/// draw per such component, in component order).
std::vector<int> pick_components(const MessyMesh& m, Rng& rng, size_t min_faces, double p);
/// Faces of every component (index = component id), ascending.
std::vector<std::vector<int>> faces_by_component(const MessyMesh& m);
/// Corner k of face f replaced by its copy in `copies` (made at `at(position)` the first time).
template <typename Where>
int copy_corner(MessyMesh& m, int f, int k, std::map<int, int>& copies, const Where& at) {
  const int v = m.F[static_cast<size_t>(f)][static_cast<size_t>(k)];
  auto it = copies.find(v);
  if (it == copies.end())
    it = copies.emplace(v, m.add_vertex(at(m.V[static_cast<size_t>(v)]))).first;
  return it->second;
}

/// The shape's mesh, labels, components and names.
MessyMesh to_messy_mesh(const Shape& shape);
/// Back to a Shape called `name`: removed components' faces are dropped, components without
/// faces are dropped and the rest renumbered in order (names kept), vertices used by no face
/// are kept only when `keep_unused_vertices`.
Shape to_shape(const MessyMesh& m, const std::string& name, bool keep_unused_vertices = false);

}  // namespace partsynth::sample

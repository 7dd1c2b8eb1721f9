// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include "partsynth/sample/messy_mesh.h"

#include <Eigen/Geometry>

namespace partsynth::sample {

int MessyMesh::add_vertex(const Eigen::Vector3d& p) {
  V.push_back(p);
  return static_cast<int>(V.size()) - 1;
}

int MessyMesh::add_component(const std::string& name) {
  component_names.push_back(name);
  removed.push_back(0);
  return static_cast<int>(component_names.size()) - 1;
}

void MessyMesh::add_face(int a, int b, int c, int face_label, int face_component) {
  F.push_back({a, b, c});
  label.push_back(face_label);
  component.push_back(face_component);
}

std::vector<int> MessyMesh::faces_of(int c) const {
  std::vector<int> out;
  for (int f = 0; f < num_faces(); ++f)
    if (component[static_cast<size_t>(f)] == c) out.push_back(f);
  return out;
}

int MessyMesh::component_label(int c) const {
  for (int f = 0; f < num_faces(); ++f)
    if (component[static_cast<size_t>(f)] == c) return label[static_cast<size_t>(f)];
  return -1;
}

double MessyMesh::area(int f) const {
  const auto& t = F[static_cast<size_t>(f)];
  return 0.5 * (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]).norm();
}

Eigen::Vector3d MessyMesh::normal(int f) const {
  const auto& t = F[static_cast<size_t>(f)];
  const Eigen::Vector3d n = (V[t[1]] - V[t[0]]).cross(V[t[2]] - V[t[0]]);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

Eigen::Vector3d MessyMesh::centroid(int f) const {
  const auto& t = F[static_cast<size_t>(f)];
  return (V[t[0]] + V[t[1]] + V[t[2]]) / 3.0;
}

double MessyMesh::diagonal() const {
  if (V.empty()) return 0;
  Eigen::Vector3d lo = V[0], hi = V[0];
  for (const auto& p : V) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

std::map<int, std::vector<int>> components_by_label(const MessyMesh& m) {
  std::vector<int> label(static_cast<size_t>(m.num_components()), -1);
  for (int f = 0; f < m.num_faces(); ++f)
    label[static_cast<size_t>(m.component[static_cast<size_t>(f)])] =
        m.label[static_cast<size_t>(f)];
  std::map<int, std::vector<int>> out;
  for (int c = 0; c < m.num_components(); ++c)
    if (label[static_cast<size_t>(c)] >= 0 && !m.removed[static_cast<size_t>(c)])
      out[label[static_cast<size_t>(c)]].push_back(c);
  return out;
}

std::vector<std::vector<int>> repeated_label_components(const MessyMesh& m) {
  std::vector<std::vector<int>> out;
  for (auto& [label, comps] : components_by_label(m))
    if (comps.size() >= 2) out.push_back(comps);
  return out;
}

std::vector<std::vector<int>> faces_by_component(const MessyMesh& m) {
  std::vector<std::vector<int>> out(static_cast<size_t>(m.num_components()));
  for (int f = 0; f < m.num_faces(); ++f)
    out[static_cast<size_t>(m.component[static_cast<size_t>(f)])].push_back(f);
  return out;
}

std::vector<int> pick_components(const MessyMesh& m, Rng& rng, size_t min_faces, double p) {
  const std::vector<std::vector<int>> by = faces_by_component(m);
  std::vector<int> out;
  for (size_t c = 0; c < by.size(); ++c)
    if (!m.removed[c] && !by[c].empty() && by[c].size() >= min_faces && rng.chance(p))
      out.push_back(static_cast<int>(c));
  return out;
}

MessyMesh to_messy_mesh(const Shape& shape) {
  MessyMesh m;
  const Mesh& mesh = shape.mesh;
  m.V.reserve(static_cast<size_t>(mesh.num_vertices()));
  for (int v = 0; v < mesh.num_vertices(); ++v) m.V.push_back(mesh.V.row(v).transpose());
  const int ncomp = shape.num_faces() ? shape.components.maxCoeff() + 1 : 0;
  for (int c = 0; c < ncomp; ++c)
    m.add_component(static_cast<size_t>(c) < shape.component_names.size()
                        ? shape.component_names[c]
                        : "part_" + std::to_string(c));
  for (int f = 0; f < mesh.num_faces(); ++f)
    m.add_face(mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2), shape.labels[f], shape.components[f]);
  return m;
}

Shape to_shape(const MessyMesh& m, const std::string& name, bool keep_unused_vertices) {
  std::vector<int> comp_id(m.component_names.size(), -1);
  std::vector<int> vert_id(m.V.size(), -1);
  Shape s;
  s.name = name;
  int nf = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    if (!m.removed[static_cast<size_t>(m.component[static_cast<size_t>(f)])]) ++nf;
  s.mesh.F.resize(nf, 3);
  s.labels.resize(nf);
  s.components.resize(nf);
  int next_v = 0, next_c = 0, at = 0;
  if (keep_unused_vertices)
    for (size_t v = 0; v < m.V.size(); ++v) vert_id[v] = next_v++;
  for (int f = 0; f < m.num_faces(); ++f) {
    const int c = m.component[static_cast<size_t>(f)];
    if (m.removed[static_cast<size_t>(c)]) continue;
    if (comp_id[static_cast<size_t>(c)] < 0) {
      comp_id[static_cast<size_t>(c)] = next_c++;
      s.component_names.push_back(m.component_names[static_cast<size_t>(c)]);
    }
    for (int k = 0; k < 3; ++k) {
      int& id = vert_id[static_cast<size_t>(m.F[static_cast<size_t>(f)][k])];
      if (id < 0) id = next_v++;
      s.mesh.F(at, k) = id;
    }
    s.labels[at] = m.label[static_cast<size_t>(f)];
    s.components[at] = comp_id[static_cast<size_t>(c)];
    ++at;
  }
  s.mesh.V.resize(next_v, 3);
  for (size_t v = 0; v < m.V.size(); ++v)
    if (vert_id[v] >= 0) s.mesh.V.row(vert_id[v]) = m.V[v].transpose();
  return s;
}

}  // namespace partsynth::sample

// Tested by tests/sample/structure_test.cpp (the parts, labels and components of assembled shapes).
#include "partsynth/sample/assembly.h"

#include "partsynth/core/error.h"

namespace partsynth::sample {

int ShapeAssembler::add_part(const std::string& component_name, const std::string& label,
                             const std::vector<Mesh>& shells) {
  const auto l = labels_.find(label);
  if (!l)
    throw PreconditionError("sample: label '" + label + "' is not in the collection's label set");
  const int component = static_cast<int>(names_.size());
  names_.push_back(component_name);
  for (const auto& s : shells) {
    meshes_.push_back(s);
    mesh_label_.push_back(*l);
    mesh_component_.push_back(component);
  }
  return component;
}

int ShapeAssembler::add_part(const std::string& component_name, const std::string& label,
                             const Mesh& shell) {
  return add_part(component_name, label, std::vector<Mesh>{shell});
}

Shape ShapeAssembler::finish(const std::string& name, bool ground) const {
  int nv = 0, nf = 0;
  for (const auto& m : meshes_) {
    nv += m.num_vertices();
    nf += m.num_faces();
  }
  Shape s;
  s.name = name;
  s.mesh.V.resize(nv, 3);
  s.mesh.F.resize(nf, 3);
  s.labels.resize(nf);
  s.components.resize(nf);
  int v = 0, f = 0;
  for (size_t i = 0; i < meshes_.size(); ++i) {
    const Mesh& m = meshes_[i];
    s.mesh.V.middleRows(v, m.num_vertices()) = m.V;
    s.mesh.F.middleRows(f, m.num_faces()) = m.F.array() + v;
    s.labels.segment(f, m.num_faces()).setConstant(mesh_label_[i]);
    s.components.segment(f, m.num_faces()).setConstant(mesh_component_[i]);
    v += m.num_vertices();
    f += m.num_faces();
  }
  s.component_names = names_;
  if (ground && nv > 0) {
    const double min_y = s.mesh.V.col(1).minCoeff();
    s.mesh.V.col(1).array() -= min_y;
  }
  return s;
}

}  // namespace partsynth::sample

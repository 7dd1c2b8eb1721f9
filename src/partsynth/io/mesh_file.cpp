#include "partsynth/io/mesh_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/core/mesh_shape.h"
#include "partsynth/core/name_check.h"
#include "partsynth/io/gltf_reader.h"
#include "partsynth/io/obj_reader.h"
#include "partsynth/io/off_reader.h"
#include "partsynth/io/ply_reader.h"
#include "partsynth/io/stl_reader.h"

namespace partsynth {
namespace {

/// Renumber the component ids of `s` to 0..k-1 in increasing id order; names follow their ids.
void compact_components(Shape& s) {
  std::vector<int> ids(s.components.data(), s.components.data() + s.components.size());
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<std::string> names(ids.size());
  for (size_t r = 0; r < ids.size(); ++r)
    if (static_cast<size_t>(ids[r]) < s.component_names.size())
      names[r] = s.component_names[static_cast<size_t>(ids[r])];
  for (Eigen::Index f = 0; f < s.components.size(); ++f)
    s.components[f] =
        static_cast<int>(std::lower_bound(ids.begin(), ids.end(), s.components[f]) - ids.begin());
  s.component_names = std::move(names);
}

}  // namespace

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool is_mesh_file(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".glb" ||
         ext == ".gltf";
}

MeshFile read_mesh_file(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".off") return read_off(path);
  if (ext == ".obj") return read_obj(path);
  if (ext == ".ply") return read_ply(path);
  if (ext == ".stl") return read_stl(path);
  if (ext == ".glb" || ext == ".gltf") return read_gltf(path);
  throw InputError(path.string(), "",
                   "unknown mesh format '" + path.extension().string() +
                       "' (expected .off, .obj, .ply, .stl, .glb, .gltf)");
}

void finish_mesh_file(MeshFile& file, const std::filesystem::path& path) {
  const std::string fname = path.string();
  Shape& s = file.shape;
  s.name = path.stem().string();
  s.source_path = fname;
  const Mesh& m = s.mesh;
  const int nf = m.num_faces(), nv = m.num_vertices();
  if (nf == 0) throw InputError(fname, "", "the mesh has no faces");
  require_vertices_shape(fname, m.V);  // the readers build V with 3 columns: a bug otherwise
  if (const int v = first_vertex_out_of_range(m.V); v >= 0)
    throw InputError(fname, "vertex " + std::to_string(v), coordinate_range_problem(m.V, v));
  if (const MeshShapeProblem p = faces_shape_problem(m.F, nv))
    throw InputError(fname, p.element, p.problem);
  if (s.labels.size() == 0) s.labels = Eigen::VectorXi::Constant(nf, -1);
  if (s.labels.size() != nf)
    throw InputError(fname, "",
                     "internal error: " + std::to_string(s.labels.size()) + " labels for " +
                         std::to_string(nf) + " faces");
  for (int f = 0; f < nf; ++f)
    if (s.labels[f] < -1)
      throw InputError(fname, "face " + std::to_string(f),
                       "label " + std::to_string(s.labels[f]) +
                           " is invalid (labels are >= 0, or -1 for unlabeled)");
  if (s.components.size() == 0) s.components = Eigen::VectorXi::Zero(nf);
  if (s.components.size() != nf)
    throw InputError(fname, "",
                     "internal error: " + std::to_string(s.components.size()) +
                         " component ids for " + std::to_string(nf) + " faces");
  for (int f = 0; f < nf; ++f)
    if (s.components[f] < 0)
      throw InputError(fname, "face " + std::to_string(f),
                       "component " + std::to_string(s.components[f]) + " is negative");
  if (s.components.maxCoeff() >= nf) compact_components(s);
  if (!file.face_colors.empty() && file.face_colors.size() != static_cast<size_t>(nf))
    throw InputError(fname, "", "internal error: face colours not one per face");
  if (!file.face_materials.empty()) {
    if (file.face_materials.size() != static_cast<size_t>(nf))
      throw InputError(fname, "", "internal error: face materials not one per face");
    for (int f = 0; f < nf; ++f)
      if (file.face_materials[static_cast<size_t>(f)] < -1 ||
          file.face_materials[static_cast<size_t>(f)] >=
              static_cast<int>(file.material_names.size()))
        throw InputError(fname, "face " + std::to_string(f), "internal error: bad material index");
  }
  for (size_t i = 0; i < file.material_names.size(); ++i)
    check_name(file.material_names[i], fname, "material " + std::to_string(i), "material name");
  for (size_t i = 0; i < file.raw_label_names.size(); ++i)
    check_name(file.raw_label_names[i], fname, "label " + std::to_string(i), "label name");
  for (size_t i = 0; i < s.component_names.size(); ++i)
    check_name(s.component_names[i], fname, "component " + std::to_string(i), "component name");
}

}  // namespace partsynth

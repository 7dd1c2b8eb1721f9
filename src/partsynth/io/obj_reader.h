#pragma once
/// Wavefront OBJ reader (tinyobjloader) with partsynth's group/label convention.
#include <filesystem>

#include "partsynth/io/mesh_file.h"

namespace partsynth {

/// Read an OBJ file with tinyobjloader (polygons triangulated; normals, texture coordinates and
/// the .mtl file ignored). Every group/object (tinyobj shape) becomes a component named after it;
/// groups with the same name are one component. When the file has no named groups or objects,
/// components are its materials (`usemtl` names; faces before any usemtl one more component),
/// else the connected components over shared vertices. Every face's `usemtl` name goes to
/// face_materials / material_names (for `--labels-from material`).
/// Labels: a file written by write_obj ("# partsynth-part" / "# partsynth-label" /
/// "# partsynth-face-order" comments) gets its labels, label names, components and face order
/// back exactly; otherwise, when every group is
/// named "part_<k>_<label name>", each distinct label name becomes a raw label (in order of
/// appearance, "unlabeled" = -1) with raw_label_names set. Else the file has no labels.
/// Before tinyobjloader runs, the text is checked: `v` lines need 3+ numeric, finite
/// coordinates, `f` lines 3+ integer vertex references inside [1, #v] (or valid negative ones).
/// Throws InputError(path, "line N" / "", problem) for those problems, for every tinyobjloader
/// error and every warning that is not about materials, and for files without faces.
MeshFile read_obj(const std::filesystem::path& path);

/// read_obj on bytes already in memory; `path` names them in messages and gives shape.name.
MeshFile parse_obj(const std::string& data, const std::filesystem::path& path);

}  // namespace partsynth

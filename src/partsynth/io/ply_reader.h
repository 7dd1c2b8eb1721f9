#pragma once
/// Stanford polygon file (.ply) reader: ascii, binary_little_endian and binary_big_endian.
#include <filesystem>

#include "partsynth/io/mesh_file.h"

namespace partsynth {

/// Read a PLY file. Needs element "vertex" with scalar properties x, y, z (any numeric type) and
/// element "face" with a list property "vertex_indices" or "vertex_index" (any integer count and
/// index types); every other element and property is skipped with its correct size.
/// Optional integer face properties: "label" (raw label, -1 = unlabeled; sets has_labels) and
/// "component" (component id >= 0; written by write_ply). Without "component", components are
/// the connected components over shared vertices. Header comments "partsynth-label <i> <name>"
/// and "partsynth-component <i> <name>" give raw_label_names and component_names.
/// Colours: face properties "red", "green", "blue" (integer types as 0..255, float types scaled
/// from [0, 1]) give face_colors; without them, vertex colours do (a face takes the colour two
/// or three of its corners share, else its first corner's).
/// Polygons are fan-triangulated; every triangle keeps its polygon's label, component and colour.
/// Throws InputError(path, "header" / "line N" / "<element> K", problem) on a bad header,
/// truncated data (ascii or binary), non-numeric tokens, non-finite coordinates, indices outside
/// [0, #vertices), polygons with fewer than 3 vertices, or no faces.
MeshFile read_ply(const std::filesystem::path& path);

/// read_ply on bytes already in memory; `path` names them in messages and gives shape.name.
MeshFile parse_ply(std::string_view data, const std::filesystem::path& path);

}  // namespace partsynth

#pragma once
/// Reading one mesh file of any supported format (OFF, OBJ, PLY, STL, glTF/GLB) into a Shape
/// whose labels are still the file's own raw numbers.
#include <filesystem>
#include <string>
#include <vector>

#include "partsynth/core/coordinate_range.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// What a mesh file holds before labels are mapped to a collection's LabelSet.
struct MeshFile {
  /// Geometry, components and raw labels. shape.labels has one entry per face: the raw integer
  /// from the file, or -1 (unlabeled, also for every face when the file has no labels).
  Shape shape;
  bool has_labels = false;  ///< the file carries per-face labels
  /// For files written by partsynth (OBJ/PLY/GLB conventions, see docs/FORMATS.md): the name of
  /// raw label i; may be shorter than the largest raw label + 1, entries may be empty.
  std::vector<std::string> raw_label_names;
  /// Per-face colour 0xRRGGBB (PLY face or vertex colours, STL attribute colours), -1 = none;
  /// empty when the file has no colours. Used by `--labels-from color` (labels_from.h).
  std::vector<int> face_colors;
  /// Per-face material index into material_names (OBJ `usemtl`), -1 = none; empty when the
  /// file names no materials. Used by `--labels-from material`.
  std::vector<int> face_materials;
  std::vector<std::string> material_names;
};

/// Read an .off, .obj, .ply, .stl, .glb or .gltf file, chosen by extension (case-insensitive).
/// shape.name = file stem, shape.source_path = path. Triangulates polygons; fills components.
/// Throws InputError(path, element, problem) on any bad input, including
/// "unknown mesh format '.xyz' (expected .off, .obj, .ply, .stl, .glb, .gltf)" and
/// "cannot open file: <strerror>".
MeshFile read_mesh_file(const std::filesystem::path& path);

/// True when `path` has one of the extensions read_mesh_file understands.
bool is_mesh_file(const std::filesystem::path& path);

/// Lower-case extension of `path` including the dot (".off"), or "".
std::string lower_extension(const std::filesystem::path& path);

/// Final checks and defaults shared by all readers: sets shape.name (stem) and source_path,
/// fills missing labels with -1 and missing components with 0, and verifies that the mesh has
/// faces, that face indices are in range, coordinates finite and within ±k_max_abs_coordinate
/// (core/coordinate_range.h), labels >= -1, components >= 0, face_colors / face_materials empty or
/// one per face (material indices below material_names.size()), and that every label, component and
/// material name the file records passes check_name. Component ids are renumbered 0..k-1 (in
/// increasing id order, names following their ids) when an id is not below the number of faces, so
/// that a shape never has more component ids than faces. Throws InputError(path, "face K" / "vertex
/// K" / "label K" / "component K" / "", problem) otherwise.
void finish_mesh_file(MeshFile& file, const std::filesystem::path& path);

}  // namespace partsynth

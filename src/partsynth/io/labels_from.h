#pragma once
/// Labels coded in a mesh file's colours or materials (`import --labels-from color|material`):
/// each distinct colour or material becomes one raw label, named after it.
#include <filesystem>
#include <string>
#include <string_view>

#include "partsynth/io/mesh_file.h"

namespace partsynth {

/// Where the raw labels of a mesh file come from.
enum class LabelSource {
  file,      ///< the file's own labels (PLY `label`, partsynth OBJ/GLB conventions) or a .seg
  color,     ///< MeshFile::face_colors: PLY face or vertex colours, STL attribute colours
  material,  ///< MeshFile::face_materials: OBJ `usemtl`
};

/// "file", "color" (also "colour") or "material"; throws UsageError for anything else.
LabelSource parse_label_source(std::string_view text);

/// The colour 0xRRGGBB as the label name "#rrggbb".
std::string color_label_name(int rgb);

/// Replace the raw labels of `file` by its colours or materials (nothing for LabelSource::file).
/// Raw label k is the k-th distinct colour in increasing 0xRRGGBB order (named "#rrggbb") or
/// material k in order of first `usemtl` (named after it); faces without a colour or material
/// stay unlabeled. Sets has_labels and raw_label_names.
/// Throws InputError(path, "", "--labels-from color: the file has no vertex or face colours")
/// (or "... material: the file names no materials (usemtl)") when there is nothing to take.
void take_labels_from(MeshFile& file, LabelSource source, const std::filesystem::path& path);

}  // namespace partsynth

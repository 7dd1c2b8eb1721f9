#pragma once
/// PLY writer with per-face labels and components (docs/FORMATS.md, "PLY").
#include <filesystem>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// Write `shape` as PLY, atomically: binary_little_endian (default) or ascii. Vertices are
/// "double x, y, z"; faces are "list uchar int vertex_indices" plus "int label" (-1 = unlabeled)
/// and "int component", then the label's colour as the standard face properties "uchar red,
/// green, blue" (grey for unlabeled) that MeshLab and Blender display. Header comments
/// "partsynth-label <i> <name>" and "partsynth-component <c> <name>" carry the names. Vertex and
/// face order are kept. Throws UsageError when the shape is inconsistent (see check_writable),
/// InputError on I/O failure.
void write_ply(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels,
               bool ascii = false);

}  // namespace partsynth

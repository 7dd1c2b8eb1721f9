#pragma once
/// Wavefront OBJ writer with partsynth's label convention (docs/FORMATS.md, "OBJ").
#include <filesystem>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// Write `shape` as OBJ, atomically. Vertices keep their order and full double precision
/// (shortest round-trip text). Every part (faces of one component with one label, see
/// shape_parts) is one group "g part_<p>_<label name>" ("unlabeled" for -1), parts in order of
/// their first face, faces in their original relative order. Header comments
/// "# partsynth-label <i> <name>", "# partsynth-component <c> <name>",
/// "# partsynth-part <p> <component> <label>" and, when parts interleave,
/// "# partsynth-face-order <original face index>..." let read_obj restore labels, label names,
/// components and the exact face order.
/// Materials: the file starts with "mtllib <stem>.mtl" and every group with "usemtl <label
/// name>" (blanks as '_', "unlabeled" for -1); the .mtl file written beside `path` (before it)
/// holds one material per label with its colour as Kd, so viewers show the labels. `mtl` names
/// that file when the OBJ is written under a temporary name (default: `path` with ".mtl").
/// Throws UsageError when the shape is inconsistent (see check_writable), InputError on I/O
/// failure.
void write_obj(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels,
               const std::filesystem::path& mtl = {});

}  // namespace partsynth

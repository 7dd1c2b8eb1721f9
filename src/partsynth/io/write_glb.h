#pragma once
/// Binary glTF 2.0 (.glb) writer: one node per part, one material per label
/// (docs/FORMATS.md, "glTF / GLB").
#include <filesystem>
#include <nlohmann/json.hpp>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

struct GlbOptions {
  /// Stored as the scene's "extras" when not null (e.g. provenance); any JSON value.
  nlohmann::json scene_extras;
  /// Also write per-vertex NORMAL (area-weighted, unit length).
  bool normals = true;
};

/// Write `shape` as GLB, atomically. Layout: a root node named after the shape whose children
/// are one node (and mesh) per part, in order of the part's first face, named
/// "part_<p>_<label name>"; each part's triangles keep their relative order. All parts share one
/// POSITION accessor (float32, with min/max) and optional NORMAL accessor; indices are
/// UNSIGNED_INT. Materials: one per label of `labels` (baseColorFactor = its color) plus
/// "unlabeled" (grey) when needed. Node extras {"partsynth_part", "partsynth_label",
/// "partsynth_label_index", "partsynth_component"} and root extras {"partsynth": {"labels",
/// "components", ...}} let read_gltf restore labels, label names and components. When parts
/// interleave in the face order, root extras "face_order_buffer_view" names a buffer view of
/// uint32 original face indices (one per written triangle) so read_gltf restores the order too.
/// Positions are stored as float32 (about 1e-7 relative precision).
/// Throws UsageError when the shape is inconsistent (see check_writable), InputError on I/O
/// failure.
void write_glb(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels,
               const GlbOptions& options = {});

}  // namespace partsynth

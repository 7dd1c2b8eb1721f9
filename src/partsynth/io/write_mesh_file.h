#pragma once
/// Writing a shape in the format its file name asks for.
#include <filesystem>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// Write `shape` by extension (case-insensitive): .obj → write_obj, .ply → write_ply (binary),
/// .glb → write_glb (default options), .off → write_off plus the labels as a .seg file beside
/// it (same stem). Atomic like those writers.
/// Throws UsageError for any other extension or an inconsistent shape, InputError on I/O failure.
void write_mesh_file(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels);

}  // namespace partsynth

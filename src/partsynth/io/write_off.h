#pragma once
/// Object File Format (.off) writer: geometry and label colours; the labels themselves go to a
/// .seg file (COSEG / Princeton Segmentation Benchmark layout).
#include <filesystem>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// Write `shape` as ascii OFF, atomically: "OFF", "nv nf 0", vertices in order (shortest
/// round-trip decimal text), faces in order as "3 a b c r g b" with the face's label colour as
/// integers 0..255 (grey for unlabeled), which MeshLab shows as face colours and read_off
/// ignores. Components and labels are not stored (write_seg the labels).
/// Throws UsageError when the shape is inconsistent (see check_writable), InputError on I/O
/// failure.
void write_off(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels);

}  // namespace partsynth

#pragma once
/// Object File Format (.off) reader.
#include <filesystem>

#include "partsynth/io/mesh_file.h"

namespace partsynth {

/// Read an OFF file: header "OFF" (also COFF, NOFF, CNOFF, STOFF, ...: extra vertex columns such
/// as colors and normals are ignored), '#' comments, counts "nv nf [ne]" (on the header line or
/// the next), nv vertex lines "x y z ...", nf face lines "n i0 .. i(n-1) [color]".
/// Polygons (n >= 3) are fan-triangulated; components are the connected components over shared
/// vertices; the file has no labels (all -1, has_labels = false).
/// Throws InputError(path, "line N" / "vertex K" / "face K" / "header", problem) for a missing
/// header, bad counts, non-numeric tokens, non-finite coordinates, indices outside [0, nv),
/// polygons with fewer than 3 vertices, zero faces, or fewer vertex/face lines than announced.
MeshFile read_off(const std::filesystem::path& path);

/// read_off on bytes already in memory; `path` names them in messages and gives shape.name.
MeshFile parse_off(std::string_view data, const std::filesystem::path& path);

}  // namespace partsynth

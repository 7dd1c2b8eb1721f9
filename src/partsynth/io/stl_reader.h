#pragma once
/// STereoLithography (.stl) reader, ASCII and binary. No Debian-packaged library reads STL, so
/// this is a small bounded reader of its own (docs/FORMATS.md "STL").
#include <filesystem>
#include <string_view>

#include "partsynth/io/mesh_file.h"

namespace partsynth {

/// Read an STL file. Binary when the file is exactly 84 + 50 * N bytes long with N the
/// triangle count at byte 80 (whatever its 80-byte header says, "solid" included); ASCII when it
/// starts with "solid" otherwise; anything else is refused. STL stores three corners per facet:
/// corners with bit-identical coordinates become one vertex (facet normals are ignored).
/// ASCII: `solid [name]`, facets `facet normal nx ny nz` / `outer loop` / 3 or more `vertex x y z`
/// / `endloop` / `endfacet`, `endsolid [name]`; several solids in one file are one component each
/// (named after the solid), otherwise components are the connected components over shared
/// vertices. Binary: the attribute word of a facet with bit 15 set holds a 15-bit colour (red in
/// bits 10-14, green 5-9, blue 0-4, the VisCAM / SolidView convention) that goes to
/// face_colors. The file has no labels.
/// Throws InputError(path, "line N" / "facet K" / "header", problem) for a binary size that does
/// not match its triangle count, truncated or misspelled ASCII, non-numeric or non-finite
/// coordinates, and files without facets.
MeshFile read_stl(const std::filesystem::path& path);

/// read_stl on bytes already in memory; `path` names them in messages and gives shape.name.
MeshFile parse_stl(std::string_view data, const std::filesystem::path& path);

}  // namespace partsynth

#pragma once
/// Writing a session shape (original, edited or synthesized) as OBJ, PLY or GLB with part labels
/// and per-face provenance.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "partsynth/core/shape.h"
#include "partsynth/explore/session_shape.h"

namespace partsynth {

/// The session shape as a plain Shape for the writers: mesh, per-face labels, component = part
/// index (faces in no part form one extra component "unassigned"), component names
/// "<source shape>:part<k>" plus ":copy" / ":exchanged" (so OBJ/PLY headers and GLB node extras
/// name every part's source).
Shape session_shape_to_shape(const SessionShape& shape, const CollectionContext& ctx);

/// Per-face provenance of part `part` in face order as runs [source shape name, source part,
/// first source face, count] (consecutive faces of one source part with consecutive face
/// indices form one run). part = −1: the faces in no part.
nlohmann::json provenance_runs(const SessionShape& shape, const CollectionContext& ctx, int part);

/// Write `shape` by extension (.obj, .ply, .glb; case-insensitive), atomically:
/// - GLB: write_glb's layout (one node per part, node extras with label and component); each part
///   node's extras also get "partsynth_provenance": the runs of provenance_runs in the order of
///   the node's triangles; the scene extras list the source shapes. Valid glTF 2.0.
/// - OBJ / PLY: the writers' formats plus header comments
///   "partsynth-provenance <component> <source part> <first face> <count> <source shape>", one per
///   run (readers ignore them).
/// Nothing is written on error. @throws UsageError for another extension, InputError on I/O
/// failure.
void export_session_shape(const std::filesystem::path& path, const SessionShape& shape,
                          const CollectionContext& ctx);

}  // namespace partsynth

#pragma once
/// The output of a remix: one GLB per kept shape (materials per label, per-part provenance extras:
/// export_session_shape) and remix.json — per shape its parts' sources, the steps as a synthesis
/// script that `partsynth synth --script` replays to the same shape, and every check's value —
/// optionally with thumbnails and a static contact sheet, index.html.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "partsynth/synth/remix/remix.h"

namespace partsynth {

/// remix.json's document: {"database", "seed", "count", "options", "stats", "shapes": [...]}.
/// Each shape: {"name", "file", "candidate", "base", "relations", "sources", "parts", "adjacency",
/// "symmetry", "script": {"steps"}, "checks": {name: check_to_json}, "notices"}. Part indices are
/// the GLB's components (node extras "partsynth_component").
nlohmann::json remix_to_json(const RemixResult& result, const CollectionContext& ctx,
                             const RemixOptions& options, const std::string& database);

/// The script of one kept shape as `synth --script` reads it: {"comment", "steps"}.
nlohmann::json remix_script(const RemixShape& shape);

/// Write the remix to the new folder `dir` (replaced when `force`): NAME.glb per kept shape,
/// remix.json, and with `html` thumbs/NAME.png and index.html. Everything goes to a temporary
/// sibling folder first, renamed to `dir` at the end: nothing is half-written on error.
/// @throws UsageError when dir exists without force or its parent is missing; InputError on I/O.
void write_remix_folder(const std::filesystem::path& dir, const RemixResult& result,
                        const CollectionContext& ctx, const RemixOptions& options,
                        const std::string& database, bool html, bool force);

}  // namespace partsynth

#pragma once
/// Writing a generated collection (`partsynth sample -o DIR`) as a folder that `partsynth import`
/// reads back: manifest.json, shapes/<name>.obj (one group per part) and gt/<name>.seg (label
/// index per face) — the COSEG layout of docs/SAMPLE.md. `export --all` writes the general
/// layout (write_collection.h).
#include <filesystem>
#include <functional>
#include <string>

#include "partsynth/core/collection.h"
#include "partsynth/core/progress.h"

namespace partsynth {

/// Write `c` to the folder `dir` names (new_folder_path: "chairs/" and "chairs" are the same)
/// atomically: everything goes to a sibling temporary folder that is renamed to `dir` at the end,
/// so an interrupted or failing write leaves no partial collection. Ticks `progress` per shape.
/// @throws UsageError when `dir` names no folder of its own, exists and `force` is false, or its
/// parent folder does not exist.
void write_sample_folder(const std::filesystem::path& dir, const Collection& c, bool force,
                         Progress* progress = nullptr);

/// write_sample_folder of the `count` shapes made by shape(0), shape(1), … one at a time (only
/// one is in memory: `sample` at 10,000 chairs), with collection `family` and `labels`.
void write_sample_folder(const std::filesystem::path& dir, const std::string& family,
                         const LabelSet& labels, int count, const std::function<Shape(int)>& shape,
                         bool force, Progress* progress = nullptr);

}  // namespace partsynth

#pragma once
/// Writing a collection as a folder that `partsynth import` reads back: manifest.json,
/// shapes/<name>.obj (one group per part) and gt/<name>.seg (label index per face).
#include <filesystem>

#include "partsynth/core/collection.h"
#include "partsynth/core/progress.h"

namespace partsynth::cli {

/// The folder a user's `-o` names: trailing separators dropped ("chairs/" and "chairs" are the
/// same folder), lexically normalized. Throws UsageError for a path that names no folder of its
/// own ("", "/", ".", "..", "a/..").
std::filesystem::path folder_path(const std::filesystem::path& given);

/// Write `c` to `dir` (as folder_path(dir)) atomically: everything goes to a sibling temporary folder that is renamed
/// to `dir` at the end, so an interrupted or failing write leaves no partial collection.
/// Throws UsageError when `dir` exists and `force` is false.
void write_collection_folder(const std::filesystem::path& dir, const Collection& c, bool force,
                             Progress* progress = nullptr);

}  // namespace partsynth::cli

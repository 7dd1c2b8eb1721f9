#pragma once
/// Atomic folder output: a new folder is filled under a temporary sibling name and renamed into
/// place only when everything was written, so a failure never leaves a half-written folder (and,
/// without force, an existing one is never touched).
#include <filesystem>
#include <functional>

namespace partsynth {

/// The folder `given` names ("chairs/" names "chairs"). @throws UsageError when it names no new
/// folder ("", ".", "..").
std::filesystem::path new_folder_path(const std::filesystem::path& given);

/// Fill a temporary sibling of the folder `given` names by calling fill(temporary folder) and
/// rename it to that folder (replacing an existing one when `force`). On any exception the
/// temporary folder is removed and the exception passes on.
/// @throws UsageError when the folder exists without force or its parent does not exist.
void write_folder_atomically(const std::filesystem::path& given, bool force,
                             const std::function<void(const std::filesystem::path&)>& fill);

}  // namespace partsynth

// Tested by tests/cli/collection_folder_test.cpp (new, existing and trailing-slash output folders).
#include "partsynth/io/atomic_folder.h"

#include <unistd.h>

#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace fs = std::filesystem;

fs::path new_folder_path(const fs::path& given) {
  fs::path dir = given.lexically_normal();
  // "chairs/" names the folder "chairs": its filename() is empty and its parent_path() is it.
  if (!dir.has_filename() && dir.has_relative_path()) dir = dir.parent_path();
  const std::string name = dir.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw UsageError(given.string() + ": names no new folder (give a folder name, e.g. chairs/)");
  return dir;
}

void write_folder_atomically(const fs::path& given, bool force,
                             const std::function<void(const fs::path&)>& fill) {
  const fs::path dir = new_folder_path(given);
  if (fs::exists(dir) && !force)
    throw UsageError(given.string() + ": exists (use --force to replace it)");
  const fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  if (!fs::is_directory(parent))
    throw UsageError(given.string() + ": parent folder " + parent.string() + " does not exist");
  const fs::path tmp =
      parent / (dir.filename().string() + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  try {
    fs::create_directories(tmp);
    fill(tmp);
    if (fs::exists(dir)) fs::remove_all(dir);
    fs::rename(tmp, dir);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace partsynth

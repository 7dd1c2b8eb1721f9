#include "partsynth/collection_folder.h"

#include <unistd.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "partsynth/core/error.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/write_obj.h"

namespace partsynth::cli {
namespace fs = std::filesystem;

fs::path folder_path(const fs::path& given) {
  fs::path dir = given.lexically_normal();
  // "chairs/" names the folder "chairs": its filename() is empty and its parent_path() is it.
  if (!dir.has_filename() && dir.has_relative_path()) dir = dir.parent_path();
  const std::string name = dir.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw UsageError(given.string() + ": names no new folder (give a folder name, e.g. chairs/)");
  return dir;
}

void write_collection_folder(const fs::path& given, const Collection& c, bool force,
                             Progress* progress) {
  const fs::path dir = folder_path(given);
  if (fs::exists(dir) && !force)
    throw UsageError(given.string() + ": exists (use --force to replace it)");
  fs::path parent = dir.parent_path().empty() ? fs::path(".") : dir.parent_path();
  if (!fs::is_directory(parent))
    throw UsageError(given.string() + ": parent folder " + parent.string() + " does not exist");
  const fs::path tmp = parent / (dir.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::remove_all(tmp);
  try {
    fs::create_directories(tmp / "shapes");
    fs::create_directories(tmp / "gt");
    nlohmann::json manifest;
    manifest["family"] = c.family;
    manifest["generator"] = "partsynth sample";
    manifest["labels"] = nlohmann::json::array();
    for (int i = 0; i < c.labels.size(); ++i)
      manifest["labels"].push_back({{"name", c.labels.names[i]},
                                    {"color", c.labels.colors[i]}});
    manifest["shapes"] = nlohmann::json::array();
    for (const Shape& s : c.shapes) {
      write_obj(tmp / "shapes" / (s.name + ".obj"), s, c.labels);
      write_seg(tmp / "gt" / (s.name + ".seg"), s.labels);
      manifest["shapes"].push_back(
          {{"name", s.name}, {"mesh", "shapes/" + s.name + ".obj"}, {"labels", "gt/" + s.name + ".seg"}});
      if (progress) progress->tick();
    }
    std::ofstream(tmp / "manifest.json") << manifest.dump(1) << "\n";
    if (fs::exists(dir)) fs::remove_all(dir);
    fs::rename(tmp, dir);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace partsynth::cli

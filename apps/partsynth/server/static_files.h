#pragma once
/// The static files `partsynth serve` answers (docs/API.md "Static files"): a whitelist built by
/// walking the viewer folder (web/) and the three.js package's build/ and examples/jsm/ folders.
/// Only exact URL paths of that map are served, so `..`, encoded traversal, absolute paths,
/// symlinks and every other file of the machine are 404 by construction.
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace partsynth::server {

/// A servable file: where it is and its Content-Type.
struct StaticFile {
  std::filesystem::path path;
  std::string mime;
};

/// The Content-Type for a file name by extension (application/octet-stream when unknown).
std::string mime_type(const std::filesystem::path& file);

class StaticFiles {
 public:
  /// Walk `web_dir` (served at /, with / = /index.html) and `node_modules_dir`/three/build and
  /// /three/examples/jsm (served at /node_modules/three/...). Missing folders serve nothing.
  /// Symlinks and dot-files are left out.
  StaticFiles(std::filesystem::path web_dir, std::filesystem::path node_modules_dir);

  /// The file for a decoded URL path ("/js/api.js"), or nullopt. A miss re-walks web/ (at most
  /// once a second), so files the viewer's author adds while the server runs appear.
  std::optional<StaticFile> find(const std::string& url_path);

  /// Number of files in the map.
  size_t size() const;

 private:
  struct Root {
    std::string url_prefix;  ///< "/" or "/node_modules/three/build/"
    std::filesystem::path dir;
  };
  void scan(const Root& root);

  std::vector<Root> roots_;
  mutable std::mutex mutex_;
  std::map<std::string, std::filesystem::path> files_;
  std::chrono::steady_clock::time_point last_rescan_;
};

}  // namespace partsynth::server

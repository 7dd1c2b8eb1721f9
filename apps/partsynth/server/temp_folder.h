#pragma once
/// A private temporary folder, removed with everything in it when it goes out of scope (uploads
/// are parsed from, and exports written to, files in one).
#include <filesystem>

namespace partsynth::server {

class TempFolder {
 public:
  /// Creates a fresh folder under the system's temporary directory.
  TempFolder();
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace partsynth::server

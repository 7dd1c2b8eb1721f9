#pragma once
/// Reading a whole input file into memory, with the project's error for unreadable paths.
#include <filesystem>
#include <string>
#include <string_view>

namespace partsynth {

/// The complete contents of `path`.
/// Throws InputError(path, "", "cannot open file: <strerror>") when the path is missing, is a
/// folder or cannot be read.
std::string read_file_bytes(const std::filesystem::path& path);

/// Read-only view of a whole file: memory-mapped for regular files (no copy, fast for large
/// meshes), read into memory otherwise (pipes, empty files). Not copyable.
/// The file must not be truncated by another process while the view is alive.
class FileView {
 public:
  /// Open and map `path`. Throws InputError(path, "", "cannot open file: <strerror>").
  explicit FileView(const std::filesystem::path& path);
  ~FileView();
  FileView(const FileView&) = delete;
  FileView& operator=(const FileView&) = delete;
  std::string_view bytes() const { return view_; }

 private:
  void* map_ = nullptr;
  size_t map_size_ = 0;
  std::string buffer_;
  std::string_view view_;
};

}  // namespace partsynth

#pragma once
/// Atomic file output: data goes to a temporary file in the destination's folder, which is
/// renamed over the destination only when everything was written. A failure (exception, full
/// disk, crash) never leaves a partial destination file; an existing destination stays intact.
#include <filesystem>
#include <string>
#include <string_view>

namespace partsynth {

/// A temporary file that becomes `path` on commit(). Not copyable; the destructor removes the
/// temporary file unless commit() succeeded.
class AtomicFile {
 public:
  /// Create the temporary file ".<name>.tmp-<pid>-<n>" next to `path`.
  /// Throws InputError(path, "", "cannot write file: <strerror>") when it cannot be created.
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Append n bytes. Throws InputError(path, "", "cannot write file: <strerror>") on failure.
  void write(const void* data, size_t n);
  /// Append the bytes of `s` (same errors as above).
  void write(std::string_view s) { write(s.data(), s.size()); }
  /// Flush to disk and rename over the destination. Throws InputError on failure (the temporary
  /// file is then removed and the destination is untouched).
  void commit();
  /// The temporary file's path (for tests).
  const std::filesystem::path& temp_path() const { return temp_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  std::filesystem::path path_, temp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Write `bytes` to `path` atomically (see AtomicFile). Throws InputError on I/O failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace partsynth

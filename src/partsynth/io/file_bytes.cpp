#include "partsynth/io/file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

[[noreturn]] void fail_open(const std::filesystem::path& path, int err) {
  throw InputError(path.string(), "", std::string("cannot open file: ") + std::strerror(err));
}

/// Open `path` for reading and stat it; rejects folders.
int open_file(const std::filesystem::path& path, struct stat& st) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_open(path, errno);
  if (::fstat(fd, &st) != 0) {
    int err = errno;
    ::close(fd);
    fail_open(path, err);
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    fail_open(path, EISDIR);
  }
  return fd;
}

/// Read everything from fd into a string (closes fd).
std::string read_all(const std::filesystem::path& path, int fd, size_t size_hint) {
  std::string out;
  size_t size = 0;
  out.resize(std::max<size_t>(size_hint, 1 << 12));
  for (;;) {
    if (size == out.size()) out.resize(out.size() * 2);
    ssize_t n = ::read(fd, out.data() + size, out.size() - size);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::close(fd);
      fail_open(path, err);
    }
    if (n == 0) break;
    size += static_cast<size_t>(n);
  }
  ::close(fd);
  out.resize(size);
  return out;
}

}  // namespace

std::string read_file_bytes(const std::filesystem::path& path) {
  struct stat st {};
  int fd = open_file(path, st);
  return read_all(path, fd, S_ISREG(st.st_mode) ? static_cast<size_t>(st.st_size) + 1 : 0);
}

FileView::FileView(const std::filesystem::path& path) {
  struct stat st {};
  int fd = open_file(path, st);
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    void* p = ::mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ,
                     MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      ::close(fd);
      map_ = p;
      map_size_ = static_cast<size_t>(st.st_size);
      view_ = std::string_view(static_cast<const char*>(p), map_size_);
      return;
    }
  }
  buffer_ = read_all(path, fd, S_ISREG(st.st_mode) ? static_cast<size_t>(st.st_size) + 1 : 0);
  view_ = buffer_;
}

FileView::~FileView() {
  if (map_) ::munmap(map_, map_size_);
}

}  // namespace partsynth

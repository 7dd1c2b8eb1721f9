#include "partsynth/io/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {
std::atomic<unsigned> g_counter{0};
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path) : path_(std::move(path)) {
  std::filesystem::path dir = path_.parent_path();
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    std::string name(1, '.');
    name += path_.filename().string();
    name += ".tmp-";
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(g_counter++);
    temp_ = dir.empty() ? std::filesystem::path(name) : dir / name;
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST) break;
  }
  if (fd_ < 0)
    throw InputError(path_.string(), "", std::string("cannot write file: ") + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temp_.c_str());
}

void AtomicFile::fail(const std::string& what) {
  const int err = errno;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(temp_.c_str());
  throw InputError(path_.string(), "", what + ": " + std::strerror(err));
}

void AtomicFile::write(const void* data, size_t n) {
  if (fd_ < 0) throw InputError(path_.string(), "", "cannot write file: already closed");
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("cannot write file");
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
}

void AtomicFile::commit() {
  if (fd_ < 0) throw InputError(path_.string(), "", "cannot write file: already closed");
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail("cannot write file");
  if (::close(fd_) != 0) {
    fd_ = -1;
    fail("cannot write file");
  }
  fd_ = -1;
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail("cannot write file");
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

}  // namespace partsynth

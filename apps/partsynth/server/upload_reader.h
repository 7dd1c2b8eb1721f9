#pragma once
/// Reads uploaded mesh files for `partsynth serve` (POST /api/shapes) within a time and memory
/// budget (docs/API.md "Trust model"): one upload is read at a time (others wait for it, at
/// most the time budget, then get 503), on its own thread, and the request gets 400 when the
/// reader takes longer than the budget. The readers cannot be interrupted, so a file that is
/// too expensive keeps that one thread busy until its reader ends — and further uploads wait —
/// but no request thread, no other route and no second parse. Memory is bounded by the body
/// limit (64 MiB) and the readers' own element limits, for one file at a time.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>

#include "partsynth/io/mesh_file.h"

namespace partsynth::server {

class UploadReader {
 public:
  explicit UploadReader(std::chrono::milliseconds budget);

  /// Read `bytes` as a `format` ("off", "obj", "ply", "glb") file of shape `name`.
  /// @throws HttpError 400 with the reader's message (naming NAME.FORMAT, never a temporary
  /// path) or when reading takes longer than the budget, 503 when an earlier upload is still
  /// being read after the budget, 500 when the temporary copy cannot be written.
  MeshFile read(const std::string& name, const std::string& format, const std::string& bytes) const;

 private:
  struct Slot {
    std::mutex mutex;
    std::condition_variable free;
    bool busy = false;
  };
  std::chrono::milliseconds budget_;
  std::shared_ptr<Slot> slot_ = std::make_shared<Slot>();
};

}  // namespace partsynth::server

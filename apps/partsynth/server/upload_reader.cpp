// Tested by tests/server/collection_api_test.cpp (shape and label uploads, and the hostile ones).
#include "server/upload_reader.h"

#include <exception>
#include <fstream>
#include <future>
#include <thread>

#include "partsynth/core/error.h"
#include "server/http_json.h"
#include "server/temp_folder.h"

namespace partsynth::server {
namespace {

/// One read in progress: its private copy of the upload and the reader's outcome. Shared by
/// the request and the reading thread, so that whichever ends last removes the copy.
struct Read {
  TempFolder folder;
  std::filesystem::path file;
  std::promise<MeshFile> result;
};

std::string seconds(std::chrono::milliseconds t) {
  return std::to_string(t.count() / 1000) + "." + std::to_string(t.count() % 1000 / 100) + " s";
}

}  // namespace

UploadReader::UploadReader(std::chrono::milliseconds budget) : budget_(budget) {}

MeshFile UploadReader::read(const std::string& name, const std::string& format,
                            const std::string& bytes) const {
  {
    std::unique_lock<std::mutex> lock(slot_->mutex);
    if (!slot_->free.wait_for(lock, budget_, [&] { return !slot_->busy; }))
      throw HttpError(503, "the server is still reading an earlier upload; try again later");
    slot_->busy = true;
  }
  auto job = std::make_shared<Read>();
  std::future<MeshFile> outcome = job->result.get_future();
  try {
    // The readers work on files: a private copy named like the shape.
    job->file = job->folder.path() / (name + "." + format);
    std::ofstream out(job->file, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw HttpError(500, "cannot write a temporary file");
  } catch (...) {
    const std::lock_guard<std::mutex> lock(slot_->mutex);
    slot_->busy = false;
    slot_->free.notify_one();
    throw;
  }
  std::thread([job, slot = slot_] {
    MeshFile mesh;
    std::exception_ptr error;
    try {
      mesh = read_mesh_file(job->file);
    } catch (...) {
      error = std::current_exception();
    }
    {
      const std::lock_guard<std::mutex> lock(slot->mutex);
      slot->busy = false;
    }
    slot->free.notify_one();
    if (error)
      job->result.set_exception(error);
    else
      job->result.set_value(std::move(mesh));
  }).detach();
  if (outcome.wait_for(budget_) != std::future_status::ready)
    throw HttpError(400, name + "." + format + ": reading the file takes longer than " +
                             seconds(budget_) + " (the server's limit for an upload)");
  try {
    return outcome.get();
  } catch (const InputError& e) {
    // The reader names the private copy: name the upload instead.
    std::string msg = e.what();
    const std::string copy = job->file.string();
    const std::string upload = name + "." + format;
    for (size_t at; (at = msg.find(copy)) != std::string::npos;)
      msg.replace(at, copy.size(), upload);
    const std::string folder = job->folder.path().string();
    for (size_t at; (at = msg.find(folder)) != std::string::npos;)
      msg.replace(at, folder.size(), "");
    throw HttpError(400, msg);
  }
}

}  // namespace partsynth::server

#pragma once
/// The remix job of `partsynth serve` (docs/API.md "Remix"): run_remix on the background thread
/// with progress, its output folder (GLBs, remix.json, thumbnails, contact sheet) kept in a private
/// temporary folder the remix routes serve from.
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "server/temp_folder.h"

namespace partsynth::server {

struct ServerState;

/// One remix job's output, filled in when the job is done.
class RemixOutput {
 public:
  RemixOutput();
  /// The folder written (complete once ready()).
  std::filesystem::path dir() const { return folder_.path() / "remix"; }
  bool ready() const;
  /// remix.json's document. Precondition: ready().
  nlohmann::json document() const;
  void finish(nlohmann::json document);

 private:
  TempFolder folder_;
  mutable std::mutex mutex_;
  bool ready_ = false;
  nlohmann::json doc_;
};

/// The outputs of the server's remix jobs by job id; the oldest are dropped beyond `keep`.
class RemixStore {
 public:
  explicit RemixStore(size_t keep = 4) : keep_(keep) {}
  void put(const std::string& job, std::shared_ptr<RemixOutput> output);
  std::shared_ptr<RemixOutput> find(const std::string& job) const;

 private:
  size_t keep_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<RemixOutput>> outputs_;
  std::vector<std::string> order_;
};

/// Validate a POST /api/jobs body of kind "remix" ({"kind", "count", "seed", "max_relations",
/// "relations": ["legs:seat"], "from": [names]}) and start the job; returns its id.
/// @throws HttpError 400 naming a bad field, 409 when a job runs or the collection is not analyzed.
std::string start_remix_job(ServerState& state, const nlohmann::json& body);

}  // namespace partsynth::server

// Tested by tests/server/collection_api_test.cpp (the collection reloaded after uploads and
// removals).
#include "server/collection_state.h"

#include "partsynth/core/error.h"
#include "partsynth/param/analyze_database.h"
#include "server/collection_json.h"
#include "server/http_json.h"

namespace partsynth::server {

CollectionState::CollectionState(std::filesystem::path db_file, SpatialFeatureOptions features)
    : db_file_(std::move(db_file)), features_(std::move(features)) {
  const Database db = open();
  StoredAnalysis stored = read_analysis(db);
  if (stored.analysis) {
    context_ = std::make_shared<const CollectionContext>(
        make_collection_context(db.load_collection(), std::move(*stored.analysis), features_));
  } else {
    // Not analyzed, or the shapes changed since: served with analyzed = false.
    stale_ = stored.status == AnalysisStatus::stale;
  }
}

Database CollectionState::open() const { return Database::open(db_file_); }

std::shared_ptr<const CollectionContext> CollectionState::context() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return context_;
}

std::shared_ptr<const CollectionContext> CollectionState::require_context() const {
  auto ctx = context();
  if (!ctx)
    throw HttpError(409, db_file_.filename().string() +
                             " is not analyzed yet: run an analyze job (POST /api/jobs "
                             "{\"kind\": \"analyze\"}) or `partsynth analyze`");
  return ctx;
}

void CollectionState::reload_context(const Database& db) {
  auto ctx = std::make_shared<const CollectionContext>(load_collection_context(db, features_));
  std::lock_guard<std::mutex> lock(mutex_);
  context_ = std::move(ctx);
  stale_ = false;
  ++generation_;
}

bool CollectionState::analysis_stale() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stale_;
}

void CollectionState::shapes_changed() {
  std::lock_guard<std::mutex> lock(mutex_);
  stale_ = true;
  ++generation_;
}

void CollectionState::labels_changed() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++generation_;
}

std::shared_ptr<const nlohmann::json> CollectionState::collection_json() const {
  std::shared_ptr<const CollectionContext> ctx;
  bool stale;
  long generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (cached_ && cached_generation_ == generation_) return cached_;
    ctx = context_;
    stale = stale_;
    generation = generation_;
  }
  auto j = std::make_shared<const nlohmann::json>(build_collection_json(open(), ctx.get(), stale));
  std::lock_guard<std::mutex> lock(mutex_);
  if (generation == generation_) {
    cached_ = j;
    cached_generation_ = generation;
  }
  return j;
}

std::shared_ptr<const std::vector<std::string>> CollectionState::shape_names() const {
  long generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (names_ && names_generation_ == generation_) return names_;
    generation = generation_;
  }
  auto names = std::make_shared<std::vector<std::string>>();
  for (const Database::ShapeRow& row : open().list_shapes()) names->push_back(row.name);
  std::lock_guard<std::mutex> lock(mutex_);
  if (generation == generation_) {
    names_ = names;
    names_generation_ = generation;
  }
  return names;
}

long CollectionState::generation() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generation_;
}

}  // namespace partsynth::server

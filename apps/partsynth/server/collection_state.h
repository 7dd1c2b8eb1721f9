#pragma once
/// The one collection database `partsynth serve` works on, shared by all request threads: its
/// path, the loaded CollectionContext (the unchanging originals sessions search, thesis §5.3),
/// and a cache of the /api/collection answer. A Database object is not thread-safe, so every
/// request opens its own connection (cheap: SQLite, WAL).
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "partsynth/explore/collection_context.h"
#include "partsynth/graph/spatial_features.h"
#include "partsynth/store/database.h"

namespace partsynth::server {

class CollectionState {
 public:
  /// Open `db_file` once to check it (@throws StoreError when it is not a partsynth database or
  /// is unreadable) and load its context when it is analyzed (analyzed with `features`).
  CollectionState(std::filesystem::path db_file, SpatialFeatureOptions features);

  /// A new connection to the database (one per request or thread).
  Database open() const;
  const std::filesystem::path& db_file() const { return db_file_; }
  const SpatialFeatureOptions& features() const { return features_; }

  /// The current context, or null when the database has not been analyzed (or was stale at
  /// startup). Sessions keep the pointer they were created with.
  std::shared_ptr<const CollectionContext> context() const;
  /// The context, or HttpError 409 "not analyzed".
  std::shared_ptr<const CollectionContext> require_context() const;
  /// Load the context from `db` and swap it in atomically (after an analyze job).
  /// @throws UsageError when the database is not analyzed.
  void reload_context(const Database& db);

  /// True when the shapes changed since the analysis (upload, delete, painted labels).
  bool analysis_stale() const;
  /// Record that the shapes changed: the collection answer is rebuilt, the analysis is stale.
  void shapes_changed();
  /// Record that the labels changed (the collection answer is rebuilt).
  void labels_changed();

  /// The /api/collection answer (docs/API.md), cached until something changes (shared, not
  /// copied: 10,000 shapes make a megabyte of JSON).
  std::shared_ptr<const nlohmann::json> collection_json() const;

  /// The shapes' names in database order (the API's shape indices), cached until the shapes
  /// change (a slider answer maps its best fit to an index without opening the database).
  std::shared_ptr<const std::vector<std::string>> shape_names() const;

  /// Bumped by every change of the shapes, labels or analysis: what is cached for one
  /// generation (the answers above, EncodedMeshCache) is stale in the next.
  long generation() const;

 private:
  std::filesystem::path db_file_;
  SpatialFeatureOptions features_;
  mutable std::mutex mutex_;
  std::shared_ptr<const CollectionContext> context_;
  bool stale_ = false;
  long generation_ = 0;  ///< bumped by every change; a cached answer of an older one is dropped
  mutable std::shared_ptr<const nlohmann::json> cached_;
  mutable long cached_generation_ = -1;
  mutable std::shared_ptr<const std::vector<std::string>> names_;
  mutable long names_generation_ = -1;
};

}  // namespace partsynth::server

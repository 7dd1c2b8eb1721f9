#pragma once
/// The collection database: one SQLite file (.psdb) per collection holding its label set, its
/// shapes (meshes, per-face labels and components) and cached stage results keyed by content
/// and settings hashes.
///
/// Durability: WAL journal, synchronous=NORMAL. Every change is made inside a transaction, so a
/// process killed at any moment (SIGKILL, crash) leaves the last committed state; WAL with
/// synchronous=NORMAL also stays consistent across power loss (it may lose only the last
/// commits). A Database object is not thread-safe; use one per thread or process — several
/// processes may open the same file (readers never block the writer; writers wait up to
/// k_busy_timeout_ms for each other).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "partsynth/core/collection.h"
#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

class Database {
 public:
  /// Version of the schema this code reads and writes (PRAGMA user_version and
  /// meta.schema_version).
  static constexpr int k_schema_version = 1;
  /// PRAGMA application_id of every partsynth database ("PSDB" in ASCII).
  static constexpr int32_t k_application_id = 0x50534442;
  /// How long a write waits for another process's write lock before failing with StoreError.
  static constexpr int k_busy_timeout_ms = 10000;

  /// A shape's row without its geometry (cheap to list).
  struct ShapeRow {
    int64_t id = 0;            ///< import order; never reused
    std::string name;          ///< unique
    std::string source_path;   ///< file the shape was read from, "" when generated
    std::string content_hash;  ///< to_hex(shape_content_hash(shape)) of the stored shape
    int num_vertices = 0;
    int num_faces = 0;
  };

  /// A shape's row with its per-face labels and components but not its geometry: what `info`
  /// and the server's collection answer need, read without decoding (or hashing) the mesh.
  struct ShapeLabels {
    ShapeRow row;
    Eigen::VectorXi labels;      ///< #F label indices (−1 unlabeled)
    Eigen::VectorXi components;  ///< #F component ids
  };

  /// Open an existing database. Throws StoreError "FILE: cannot open: …" when the file is
  /// missing or unreadable, "FILE: not a partsynth database" for any other file (text, another
  /// SQLite database), "FILE: schema version N, this partsynth reads version M" for another
  /// version. Never modifies a file it rejects.
  static Database open(const std::filesystem::path& file);

  /// Create a new, empty database at `file`, or open it (as open()) when it already exists.
  /// The parent folder must exist (StoreError "FILE: cannot create: folder P does not exist").
  static Database create_or_open(const std::filesystem::path& file);

  ~Database();
  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // --- metadata ---------------------------------------------------------------------------

  /// Set metadata `key` to `value` (e.g. "family"). The keys "schema_version" and "created_by"
  /// are managed by the store: setting them throws UsageError.
  void set_meta(const std::string& key, const std::string& value);
  /// The metadata value for `key`, or nullopt.
  std::optional<std::string> meta(const std::string& key) const;

  // --- labels -----------------------------------------------------------------------------

  /// The collection's label set (label i = row id i). Throws StoreError when the stored ids are
  /// not 0..n-1.
  LabelSet labels() const;
  /// Replace the label set. Names must be non-empty and distinct (UsageError); missing colors
  /// are filled from palette_color().
  void put_labels(const LabelSet& labels);

  // --- shapes -----------------------------------------------------------------------------

  /// Every shape's row, ordered by id (import order).
  std::vector<ShapeRow> list_shapes() const;
  /// Every shape's row with its labels and components, ordered by id, without the vertices and
  /// faces (a metadata-only read: nothing of the mesh is decoded). The blobs' sizes are checked
  /// against num_faces (StoreError "FILE: shape X: labels: …"); the content hash, which covers
  /// the mesh, is checked only by load_shape / load_collection.
  std::vector<ShapeLabels> list_shape_labels() const;
  /// The row of the shape called `name`, or nullopt.
  std::optional<ShapeRow> find_shape(const std::string& name) const;
  /// The full shape called `name`: mesh, labels, components, component names. Throws
  /// UsageError "no shape named X in FILE" when missing, StoreError "FILE: shape X: COLUMN: …"
  /// when a stored column is corrupt (wrong blob size, content hash mismatch).
  Shape load_shape(const std::string& name) const;
  /// The whole collection (family from meta "family", labels, shapes in id order), read from
  /// one consistent snapshot.
  Collection load_collection() const;
  /// Insert the shape, or update the one with the same name (keeping its id). Returns false
  /// and writes nothing when the stored shape is identical: same content hash
  /// (shape_content_hash), source path and component names. Throws InputError "NAME: COLUMN:
  /// PROBLEM" for an inconsistent shape (labels/components not #F long, a coordinate not in ±1e12,
  /// face index out of range, label < -1 or >= labels().size(), component < 0); UsageError: no name
  bool put_shape(const Shape& shape);
  /// Remove the shape called `name` and all its stage results. Throws UsageError when missing.
  void remove_shape(const std::string& name);
  /// Hash (16 hex digits) of the shape's stored geometry only — vertex and face counts and
  /// blobs, not its labels or components: the cache key of results that depend on the mesh
  /// alone (co-analysis features, geometric segmentations), so relabeling keeps them valid.
  /// Throws UsageError when no shape is called `name`.
  std::string geometry_hash(const std::string& name) const;

  // --- stage results ----------------------------------------------------------------------

  /// Store an opaque result of `stage` for `shape` ("" for a collection-wide result), computed
  /// with settings hashing to `settings_hash` from input hashing to `content_hash`. Replaces
  /// the previous result of (stage, shape).
  void put_result(const std::string& stage, const std::string& shape,
                  const std::string& settings_hash, const std::string& content_hash,
                  const std::string& blob);
  /// The stored result of (stage, shape) when it is present and was computed with the same
  /// settings_hash and content_hash (i.e. it is still valid); else nullopt.
  std::optional<std::string> get_result(const std::string& stage, const std::string& shape,
                                        const std::string& settings_hash,
                                        const std::string& content_hash) const;
  /// Remove every result of `stage`.
  void clear_results(const std::string& stage);

  // --- transactions -----------------------------------------------------------------------

  /// Run fn inside one transaction (BEGIN IMMEDIATE … COMMIT); on an exception roll back
  /// everything fn did and rethrow. Nested calls join the outer transaction (as a savepoint:
  /// an exception caught inside the outer fn undoes only the inner call's changes).
  void transaction(const std::function<void()>& fn);

  /// The database file.
  const std::filesystem::path& path() const;

 private:
  struct Impl;
  explicit Database(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace partsynth

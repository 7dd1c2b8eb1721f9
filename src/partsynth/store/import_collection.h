#pragma once
/// Writing a Collection (as read by io) into a collection database, resumably.
#include <map>
#include <string>

#include "partsynth/core/collection.h"
#include "partsynth/core/progress.h"
#include "partsynth/core/shape_stream.h"
#include "partsynth/store/database.h"

namespace partsynth {

/// What import_collection did: shapes written (new or changed) and shapes skipped (unchanged).
struct ImportReport {
  int written = 0;
  int skipped = 0;
};

/// Shapes written per transaction by import_collection.
inline constexpr int k_import_batch_size = 16;

/// Write every shape of `collection` into `db`, in one transaction per batch of
/// k_import_batch_size shapes, so an interrupted run keeps its finished batches and a re-run
/// skips the shapes whose stored copy is unchanged (Database::put_shape).
///
/// Labels are merged by name in the first transaction: labels already in the database keep
/// their ids (and colors), new ones are appended; each shape's labels are re-indexed to the
/// merged ids before it is written. meta "family" is set from collection.family when absent;
/// every row of `meta` (e.g. "shape/<name>/shapenet_model_id" from a dataset importer) is set
/// in the first transaction.
/// Ticks `progress` (may be null) once per shape. Throws InputError, before writing anything, for
/// a shape, label or family name that fails check_name, and for a shape whose label index is
/// outside the collection's label set (or that put_shape rejects); UsageError when two shapes
/// share a name; batches committed before the error stay written (import_collection_file is
/// all or nothing).
ImportReport import_collection(Database& db, const Collection& collection,
                               Progress* progress = nullptr,
                               const std::map<std::string, std::string>& meta = {});

/// import_collection of shapes read one at a time (one shape in memory). The same batches,
/// label merging and checks, except that a shape's name and the labels it brings are checked
/// when it is read, so the batches before a bad shape are written (import_collection_file's
/// stream form is still all or nothing). The stream's labels are merged again whenever they
/// grow; the database's labels end up as import_collection of the whole collection leaves them.
ImportReport import_collection(Database& db, ShapeStream& shapes, Progress* progress = nullptr,
                               const std::map<std::string, std::string>& meta = {});

/// import_collection into the database file `file`, all or nothing:
/// - `file` does not exist: the shapes go into a new temporary database
///   ".<file name>.importing-<pid>" in the same folder, renamed to `file` once complete and
///   closed. A process killed before leaves no database at `file` (only that hidden temporary
///   file); any error removes the temporary file.
/// - `file` exists: the whole import is one transaction, so an error or a kill leaves the
///   database exactly as it was.
/// Throws what Database::create_or_open and import_collection throw, StoreError when the
/// temporary file cannot be renamed.
ImportReport import_collection_file(const std::filesystem::path& file, const Collection& collection,
                                    Progress* progress = nullptr,
                                    const std::map<std::string, std::string>& meta = {});

/// import_collection_file of shapes read one at a time (what `import` of a collection folder
/// does): the same all-or-nothing rules, with a bad shape found while reading.
ImportReport import_collection_file(const std::filesystem::path& file, ShapeStream& shapes,
                                    Progress* progress = nullptr,
                                    const std::map<std::string, std::string>& meta = {});

}  // namespace partsynth

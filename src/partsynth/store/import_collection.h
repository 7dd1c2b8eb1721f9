#pragma once
/// Writing a Collection (as read by io) into a collection database, resumably.
#include "partsynth/core/collection.h"
#include "partsynth/core/progress.h"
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
/// merged ids before it is written. meta "family" is set from collection.family when absent.
/// Ticks `progress` (may be null) once per shape. Throws InputError for a shape whose label
/// index is outside the collection's label set (or that put_shape rejects), UsageError when two
/// shapes share a name; batches committed before the error stay written.
ImportReport import_collection(Database& db, const Collection& collection,
                               Progress* progress = nullptr);

}  // namespace partsynth

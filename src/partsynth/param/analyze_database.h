#pragma once
/// `analyze` over a collection database: per-shape graphs and features (cached by content hash and
/// settings), then the relations of the whole collection (thesis §4.3), stored transactionally.
#include <optional>
#include <string>
#include <vector>

#include "partsynth/core/progress.h"
#include "partsynth/param/collection_analysis.h"
#include "partsynth/store/database.h"

namespace partsynth {

struct AnalyzeReport {
  int computed = 0;                ///< shapes whose graph was (re)computed
  int reused = 0;                  ///< shapes whose stored graph was still valid
  std::vector<std::string> notes;  ///< "shape: note" for everything skipped or degenerate
};

/// Compute (in parallel over shapes) every shape graph that is missing or stale, store them in
/// batches, then fit and store the relations. Shapes that are not fully labeled are analyzed with
/// their labeled faces only and reported. Interrupting leaves finished batches stored.
/// A shape with a coordinate outside ±1e12 (core/coordinate_range.h; only a database written
/// before that range was enforced can hold one) is an InputError naming the shape and the vertex,
/// raised before anything is computed from it.
/// A non-finite value is never stored (JSON cannot hold it and every later read would fail):
/// a shape whose graph or features come out NaN or infinite is an InputError naming the shape
/// and the value's JSON pointer; a non-finite relation is a NumericalError. Either way the
/// batch with the bad value and the relations are not written.
AnalyzeReport analyze_database(Database& db, const AnalysisOptions& options,
                               Progress* progress = nullptr);

/// Whether a database has a stored analysis its shapes match.
enum class AnalysisStatus {
  current,       ///< analyzed, and the shapes are those analyzed
  not_analyzed,  ///< `analyze` never ran
  stale,         ///< analyzed, but shapes changed since (added, removed or edited)
};

/// "current", "not_analyzed" or "stale" (`info --json`'s "analysis").
const char* analysis_status_name(AnalysisStatus status);

/// The stored analysis of a database, when there is a current one.
struct StoredAnalysis {
  AnalysisStatus status = AnalysisStatus::not_analyzed;
  std::optional<CollectionAnalysis> analysis;  ///< set exactly when status is current
  std::string message;  ///< for a status other than current: "DB: not analyzed yet (run …)"
};

/// Read the stored analysis (graphs, features, relations) of a database; a database that is not
/// analyzed or stale is a status, not an error.
/// @throws StoreError when a stored result cannot be read.
StoredAnalysis read_analysis(const Database& db);

/// The stored analysis of a database that must have one (the commands that explore or synthesize).
/// @throws UsageError with read_analysis's message when the database has not been analyzed or is
/// stale (the user must run `partsynth analyze` first), StoreError when a result cannot be read.
CollectionAnalysis load_analysis(const Database& db);

/// The stored relations alone: load_analysis without the per-shape graphs and features (left
/// empty; shape_names is filled). One stored result is read instead of one per shape — what
/// `partsynth relations` needs. @throws as load_analysis.
CollectionAnalysis load_relations(const Database& db);

/// Stage names in the result table.
inline constexpr const char* k_graph_stage = "graph";
inline constexpr const char* k_relations_stage = "relations";

}  // namespace partsynth

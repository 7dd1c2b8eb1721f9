// Tested by tests/server/jobs_api_test.cpp (the job routes over HTTP).

// The jobs of docs/API.md: long work on the background thread of JobRunner. An analyze job runs
// the parameterization (thesis §4.3, analyze_database) on its own database connection and then
// swaps the reloaded collection context in; sessions keep theirs until they select a shape.
// A coanalyze job (coanalysis_routes.cpp) runs the co-analysis stage and writes the labels.
#include <algorithm>

#include "partsynth/core/progress.h"
#include "partsynth/param/analyze_database.h"
#include "server/progress_watch.h"
#include "server/remix_job.h"
#include "server/routes.h"

namespace partsynth::server {
namespace {

/// Share of an analyze job's progress bar for the per-shape loop; the rest is fitting the
/// relations (inside analyze_database, after the loop) and loading the analysis.
constexpr double k_shape_share = 0.85;

void analyze_job(ServerState& state, JobProgress& progress) {
  Database db = state.collection.open();
  const long n = static_cast<long>(db.list_shapes().size());
  progress.report(0.0, "analyzing " + std::to_string(n) + " shapes");
  AnalysisOptions options;
  options.features = state.collection.features();
  AnalyzeReport report;
  // One transaction for the whole job (analyze_database's batches become savepoints): a cancel
  // or a failure rolls every write back, so the database is left exactly as it was.
  db.transaction([&] {
    // analyze_database ticks the counter once per shape (computed or reused); a cancel reaches
    // it at once, so the loop stops at its next tick.
    Progress counter("analyze", n, /*visible=*/false);
    const ForwardCancel forward(progress, counter);
    ProgressWatch watch(
        counter,
        [&progress](long count, long total) {
          const double f = total > 0 ? std::min(1.0, static_cast<double>(count) / total) : 1.0;
          progress.report(k_shape_share * f, count < total
                                                 ? "analyzing shapes: " + std::to_string(count) +
                                                       "/" + std::to_string(total)
                                                 : "fitting the relations");
        },
        state.progress_interval);
    report = analyze_database(db, options, &counter);
    watch.stop();
    progress.check_cancelled();  // a cancel while the relations were fitted: the last chance
    progress.report(0.95, "loading the analysis (" + std::to_string(report.computed) +
                              " computed, " + std::to_string(report.reused) + " reused)");
    // Before the commit, on this connection: the analysis loaded is exactly the one written.
    state.collection.reload_context(db);
  });
}

}  // namespace

void add_job_routes(Router& router, ServerState& state) {
  router.add("POST", "/api/jobs", [&state](const httplib::Request& req, httplib::Response& res) {
    const nlohmann::json body = parse_json_body(req);
    if (!body.is_object() || !body.contains("kind") || !body["kind"].is_string())
      throw HttpError(400,
                      "'kind' is missing or not a string: the body must be "
                      "{\"kind\": \"analyze\"} or {\"kind\": \"coanalyze\", ...}");
    const std::string kind = body["kind"].get<std::string>();
    if (kind == "coanalyze") {
      send_json(res, {{"job", start_coanalysis_job(state, body)}}, 202);
      return;
    }
    if (kind == "remix") {
      send_json(res, {{"job", start_remix_job(state, body)}}, 202);
      return;
    }
    if (kind != "analyze")
      throw HttpError(400, "'kind': unknown job kind '" + kind + "' (analyze, coanalyze, remix)");
    for (auto it = body.begin(); it != body.end(); ++it)
      if (it.key() != "kind") throw HttpError(400, "unknown field '" + it.key() + "'");
    const std::string id =
        state.jobs.start(kind, [&state](JobProgress& progress) { analyze_job(state, progress); });
    send_json(res, {{"job", id}}, 202);
  });
  router.add("GET", "/api/jobs/([^/]+)",
             [&state](const httplib::Request& req, httplib::Response& res) {
               const auto status = state.jobs.status(req.matches[1].str());
               if (!status) throw HttpError(404, "no job " + req.matches[1].str());
               send_json(res, status->to_json());
             });
  router.add("DELETE", "/api/jobs/([^/]+)",
             [&state](const httplib::Request& req, httplib::Response& res) {
               const auto status = state.jobs.cancel(req.matches[1].str());
               if (!status) throw HttpError(404, "no job " + req.matches[1].str());
               send_json(res, status->to_json());
             });
}

}  // namespace partsynth::server

// The jobs of docs/API.md: long work on the background thread of JobRunner. An analyze job runs
// the parameterization (thesis §4.3, analyze_database) on its own database connection and then
// swaps the reloaded collection context in; sessions keep theirs until they select a shape.
#include "partsynth/param/analyze_database.h"
#include "server/routes.h"

namespace partsynth::server {
namespace {

void analyze_job(ServerState& state, JobProgress& progress) {
  Database db = state.collection.open();
  const size_t n = db.list_shapes().size();
  progress.report(0.0, "analyzing " + std::to_string(n) + " shapes");
  AnalysisOptions options;
  options.features = state.collection.features();
  const AnalyzeReport report = analyze_database(db, options);
  progress.report(0.9, "loading the analysis (" + std::to_string(report.computed) +
                           " computed, " + std::to_string(report.reused) + " reused)");
  state.collection.reload_context(db);
}

}  // namespace

void add_job_routes(Router& router, ServerState& state) {
  router.add("POST", "/api/jobs", [&state](const httplib::Request& req, httplib::Response& res) {
    const nlohmann::json body = parse_json_body(req);
    if (!body.is_object() || !body.contains("kind") || !body["kind"].is_string())
      throw HttpError(400, "the body must be {\"kind\": \"analyze\"}");
    const std::string kind = body["kind"].get<std::string>();
    if (kind == "coanalyze")
      throw HttpError(501, "coanalyze jobs are not implemented yet (the co-analysis stage)");
    if (kind != "analyze") throw HttpError(400, "unknown job kind '" + kind + "' (analyze)");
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
}

}  // namespace partsynth::server

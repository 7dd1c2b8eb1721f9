// Tested by tests/server/session_api_test.cpp (every session route over HTTP).

// The exploration side of docs/API.md: sessions, their meshes, steps and exports. A viewer session
// is a synthesis script replayed one step at a time (docs/SCRIPT.md, thesis §4.4–4.5): the steps
// are parsed by parse_step and run by the same ScriptRunner as `partsynth synth --script`.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <set>

#include "partsynth/core/error.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/synth/export_session_shape.h"
#include "partsynth/synth/synth_script.h"
#include "server/base64.h"
#include "server/mesh_binary.h"
#include "server/routes.h"
#include "server/shape_mesh.h"
#include "server/temp_folder.h"

namespace partsynth::server {
namespace {

using nlohmann::json;

/// The session named in the path. @throws HttpError 404.
std::shared_ptr<ViewerSession> find_session(ServerState& state, const httplib::Request& req) {
  auto s = state.sessions.find(req.matches[1].str());
  if (!s) throw HttpError(404, "no session " + req.matches[1].str() + " (the server restarted?)");
  return s;
}

void require_shape(Session& s) {
  if (!s.has_shape()) throw HttpError(409, "the session has no shape yet (select_shape first)");
}

/// The steps of a request body: one step object or {"steps": [...]}. Export steps are refused
/// (downloads are GET .../export). @throws InputError (→ 400) as parse_script does.
std::vector<ScriptStep> request_steps(const httplib::Request& req) {
  const json body = parse_json_body(req);
  std::vector<ScriptStep> steps;
  if (body.is_object() && body.contains("op"))
    steps.push_back(parse_step(body, 0, "request"));
  else
    steps = parse_script(req.body, "request").steps;
  for (const ScriptStep& st : steps)
    if (st.op == "export")
      throw HttpError(400, "step " + std::to_string(st.index) +
                               ": export is GET /api/sessions/{id}/export?format=glb|obj|ply");
  if (steps.empty()) throw HttpError(400, "no steps");
  return steps;
}

const SessionGeometry* geometry_of(Session& s) {
  return s.has_shape() ? s.shape().geometry.get() : nullptr;
}

/// The shape indices of header `X-Preview-Mesh` (comma-separated; empty entries are skipped;
/// "none" = the page has no mesh). @throws HttpError 400 for anything else.
std::set<int> preview_have(const std::string& have) {
  std::set<int> known;
  if (have == "none") return known;
  size_t start = 0;
  while (start <= have.size()) {
    size_t end = have.find(',', start);
    if (end == std::string::npos) end = have.size();
    const std::string item = have.substr(start, end - start);
    if (!item.empty()) {
      if (item.size() > 9 || item.find_first_not_of("0123456789") != std::string::npos)
        throw HttpError(400,
                        "X-Preview-Mesh must list shape indices (\"3,17,42\" or \"none\"), not '" +
                            item.substr(0, 20) + "'");
      known.insert(std::stoi(item));
    }
    start = end + 1;
  }
  return known;
}

/// With header `X-Preview-Mesh` (the collection shape indices the page has): the mesh of the last
/// best_fit's first shape, when the page lacks it, as `"preview_mesh": {"shape" (its collection
/// index), "name", "psm1": base64}` — the preview is drawn without a second request.
void add_preview_mesh(const ServerState& state, const std::set<int>& known, const json& results,
                      json& out) {
  const json* fits = nullptr;
  for (const json& r : results)
    if (r.value("op", "") == "best_fit" && r.contains("result") && r["result"].is_array())
      fits = &r["result"];
  if (!fits || fits->empty() || !(*fits)[0].contains("name")) return;
  // By name: the session's analysis may predate a removal that shifted the database's indices,
  // and the page keys its meshes by the collection's (database) index.
  const std::string fit = (*fits)[0]["name"].get<std::string>();
  const auto names = state.collection.shape_names();
  const auto it = std::find(names->begin(), names->end(), fit);
  if (it == names->end()) return;  // removed from the collection meanwhile
  const int shape = static_cast<int>(it - names->begin());
  if (known.count(shape)) return;
  std::string name;
  const std::string bytes = collection_shape_psm1(state, shape, &name);
  out["preview_mesh"] = {{"shape", shape}, {"name", name}, {"psm1", base64_encode(bytes)}};
}

/// POST /api/sessions/{id}/steps: run the steps in order; the first failing one answers 422
/// and the session keeps the states of the steps before it.
void run_steps(ServerState& state, const httplib::Request& req, httplib::Response& res) {
  const auto t_start = std::chrono::steady_clock::now();
  const std::vector<ScriptStep> steps = request_steps(req);
  const bool want_mesh = req.has_header("X-Preview-Mesh");
  const std::set<int> have =
      want_mesh ? preview_have(req.get_header_value("X-Preview-Mesh")) : std::set<int>{};
  const std::string gesture = req.get_header_value("X-Gesture");
  if (gesture.size() > 64 ||
      gesture.find_first_not_of(
          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_") != std::string::npos)
    throw HttpError(400, "X-Gesture must be an id of at most 64 letters, digits, '-' or '_'");
  const auto vs = find_session(state, req);
  std::lock_guard<std::mutex> lock(vs->mutex());
  const auto current = state.collection.context();
  vs->begin_request(gesture);
  const SessionGeometry* before = geometry_of(vs->session());
  json results = json::array();
  std::string failure;
  int failed = -1;
  double engine_ms = 0;
  for (const ScriptStep& step : steps) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      results.push_back(step_report_to_json(vs->run_step(step, current)));
    } catch (const UsageError& e) {
      failure = e.what();
      failed = step.index;
    }
    engine_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (failed >= 0) break;
  }
  vs->end_request();
  const auto t_state = std::chrono::steady_clock::now();
  json out = {{"results", results},
              {"state", vs->state_json()},
              {"mesh_changed", geometry_of(vs->session()) != before},
              {"timing_ms", {{"engine", engine_ms}}}};
  if (failed >= 0) {
    out["error"] = failure;
    out["status"] = 422;
    out["failed_step"] = failed;
  } else if (want_mesh) {
    add_preview_mesh(state, have, results, out);
  }
  send_json(res, out, failed >= 0 ? 422 : 200);
  // Server time of the request, for the viewer's timing figures (docs/BENCHMARKS.md).
  const auto ms = [](auto a, auto b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const auto t_end = std::chrono::steady_clock::now();
  char timing[160];
  std::snprintf(timing, sizeof timing, "engine;dur=%.3f, state;dur=%.3f, total;dur=%.3f", engine_ms,
                ms(t_state, t_end), ms(t_start, t_end));
  res.set_header("Server-Timing", timing);
}

/// GET /api/sessions/{id}/export?format=: the bytes export_session_shape writes, as a download.
void export_shape(ServerState& state, const httplib::Request& req, httplib::Response& res) {
  const std::string format = req.has_param("format") ? req.get_param_value("format") : "glb";
  static const std::map<std::string, std::string> types{
      {"glb", "model/gltf-binary"}, {"obj", "text/plain"}, {"ply", "application/octet-stream"}};
  const auto type = types.find(format);
  if (type == types.end()) throw HttpError(400, "?format= must be glb, obj or ply");
  const auto vs = find_session(state, req);
  std::string bytes, name;
  {
    std::lock_guard<std::mutex> lock(vs->mutex());
    require_shape(vs->session());
    const Session& s = vs->session();
    name = s.shape().name;
    const TempFolder tmp;
    const auto file = tmp.path() / ("export." + format);
    export_session_shape(file, s.shape(), s.collection());
    bytes = read_file_bytes(file);
  }
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  res.set_header("Content-Disposition",
                 "attachment; filename=\"" + (name.empty() ? "shape" : name) + "." + format + "\"");
  res.set_content(bytes, type->second);
}

}  // namespace

void add_session_routes(Router& router, ServerState& state) {
  router.add("POST", "/api/sessions", [&state](const httplib::Request&, httplib::Response& res) {
    const auto vs = state.sessions.create(state.collection.require_context());
    send_json(res, {{"session", vs->id()}}, 201);
  });
  router.add("GET", "/api/sessions/([^/]+)",
             [&state](const httplib::Request& req, httplib::Response& res) {
               const auto vs = find_session(state, req);
               std::lock_guard<std::mutex> lock(vs->mutex());
               send_json(res, vs->state_json());
             });
  router.add("GET", "/api/sessions/([^/]+)/mesh",
             [&state](const httplib::Request& req, httplib::Response& res) {
               const auto vs = find_session(state, req);
               std::lock_guard<std::mutex> lock(vs->mutex());
               require_shape(vs->session());
               const SessionGeometry& g = *vs->session().shape().geometry;
               res.set_content(encode_psm1(g.mesh, g.labels, g.part_of_face),
                               "application/octet-stream");
             });
  router.add("POST", "/api/sessions/([^/]+)/steps",
             [&state](const httplib::Request& req, httplib::Response& res) {
               run_steps(state, req, res);
             });
  router.add("GET", "/api/sessions/([^/]+)/export",
             [&state](const httplib::Request& req, httplib::Response& res) {
               export_shape(state, req, res);
             });
}

}  // namespace partsynth::server

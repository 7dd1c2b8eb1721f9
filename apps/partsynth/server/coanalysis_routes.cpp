// Tested by tests/server/coanalysis_api_test.cpp (every co-analysis route over HTTP).

// The co-analysis side of docs/API.md (thesis §5.4's features, segmentation and co-analysis
// panels): the options the panels offer, one feature of one shape as per-face values for the
// color map (through the database's feature cache), and the coanalyze job.
#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "server/coanalysis_job.h"
#include "server/coanalysis_request.h"
#include "server/routes.h"

namespace partsynth::server {
namespace {

using nlohmann::json;

/// What each feature is (thesis §3.1.1), for the panel's labels.
std::string feature_title(const std::string& name) {
  if (name == "agd") return "average geodesic distance";
  if (name == "gc") return "Gaussian curvature";
  if (name == "cf") return "conformal factor";
  if (name == "sdf") return "shape diameter function";
  if (name == "sc") return "shape context (cluster index)";
  if (name == "normal") return "normal orientation to the up axis";
  if (name == "base") return "geodesic distance from the base";
  return name;
}

/// GET /api/coanalysis/options.
json options_json() {
  const CoanalysisOptions defaults;
  json features = json::array();
  json weights = json::object();
  for (const std::string& n : feature_names()) {
    const double w = defaults.features.weight(n);
    features.push_back(
        {{"name", n}, {"title", feature_title(n)}, {"weight", w}, {"categorical", n == "sc"}});
    weights[n] = w;
  }
  json segmentation = json::array();
  for (const std::string& n : segmentation_algorithm_names()) {
    const bool counted = !segmentation_ignores_count(n);
    segmentation.push_back(
        {{"name", n}, {"parameters", counted ? json::array({"segments"}) : json::array()}});
  }
  json clustering = json::array();
  for (const std::string& n : clustering_algorithm_names()) {
    const auto algo = make_clustering_algorithm(n);
    json params = json::array();
    if (n != "passthrough") params = {"clusters"};
    clustering.push_back(
        {{"name", n}, {"requires_features", algo->requires_features()}, {"parameters", params}});
  }
  return {{"features", features},
          {"segmentation", segmentation},
          {"clustering", clustering},
          {"defaults",
           {{"segment", defaults.segmentation},
            {"segments", defaults.segments},
            {"cluster", defaults.clustering},
            {"clusters", defaults.clusters},
            {"refine", defaults.refine},
            {"keep_names", defaults.keep_names},
            {"weights", weights}}},
          {"limits", {{"segments", {1, 1000}}, {"clusters", {1, 1000}}}}};
}

/// GET /api/shapes/{index}/features?feature=NAME[&format=json|f32]: one column of the shape's
/// features, computed with every feature enabled (the default weights) through the cache.
void shape_feature(ServerState& state, std::mutex& compute, const httplib::Request& req,
                   httplib::Response& res) {
  const int index = index_in_path(req);
  const std::string name = req.get_param_value("feature");
  const auto& known = feature_names();
  std::string list;
  for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
  if (name.empty()) throw HttpError(400, "'feature' is missing: ?feature= one of " + list);
  if (std::find(known.begin(), known.end(), name) == known.end())
    throw HttpError(400, "'feature': unknown feature '" + name + "' (one of " + list + ")");
  const std::string format = req.has_param("format") ? req.get_param_value("format") : "json";
  if (format != "json" && format != "f32")
    throw HttpError(400, "'format' must be json or f32, got '" + format + "'");

  Database db = state.collection.open();
  const auto rows = db.list_shapes();
  if (index >= static_cast<int>(rows.size()))
    throw HttpError(404, "no shape " + std::to_string(index) + " (the collection has " +
                             std::to_string(rows.size()) + ")");
  FeatureOptions options;
  options.up = state.collection.features().up;
  std::vector<FaceFeatures> all;
  {
    // One computation at a time: concurrent requests for the first color map would each
    // compute the whole collection; the second then reads the first one's cache.
    const std::lock_guard lock(compute);
    all = load_or_compute_features(db, options);
  }
  const FaceFeatures& f = all.at(static_cast<size_t>(index));
  const int col = f.column(name);
  if (col < 0) throw HttpError(500, "feature " + name + " was not computed");
  std::vector<float> values(static_cast<size_t>(f.num_faces()));
  for (int i = 0; i < f.num_faces(); ++i)
    values[static_cast<size_t>(i)] = static_cast<float>(f.values(i, col));
  const auto [lo, hi] =
      values.empty() ? std::pair<float, float>{0.f, 0.f}
                     : std::pair<float, float>{*std::min_element(values.begin(), values.end()),
                                               *std::max_element(values.begin(), values.end())};
  const int categories =
      static_cast<size_t>(col) < f.categories.size() ? f.categories[static_cast<size_t>(col)] : 0;
  if (format == "f32") {
    res.set_header("X-Feature-Min", json(lo).dump());
    res.set_header("X-Feature-Max", json(hi).dump());
    res.set_header("X-Feature-Categories", std::to_string(categories));
    std::string bytes(values.size() * sizeof(float), '\0');
    if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
    res.set_content(bytes, "application/octet-stream");
    return;
  }
  send_json(res, {{"index", index},
                  {"shape", rows[static_cast<size_t>(index)].name},
                  {"feature", name},
                  {"faces", values.size()},
                  {"categories", categories},
                  {"min", lo},
                  {"max", hi},
                  {"values", values}});
}

}  // namespace

void add_coanalysis_routes(Router& router, ServerState& state) {
  router.add("GET", "/api/coanalysis/options", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, options_json());
  });
  auto compute = std::make_shared<std::mutex>();
  router.add("GET", R"(/api/shapes/(\d+)/features)",
             [&state, compute](const httplib::Request& req, httplib::Response& res) {
               shape_feature(state, *compute, req, res);
             });
}

std::string start_coanalysis_job(ServerState& state, const nlohmann::json& body) {
  const CoanalysisOptions options = parse_coanalysis_request(body, state.collection.features().up);
  if (state.collection.open().list_shapes().empty())
    throw HttpError(409, "the collection has no shapes to co-analyze");
  return state.jobs.start("coanalyze", [&state, options](JobProgress& progress) {
    run_coanalysis_job(state, options, progress);
  });
}

}  // namespace partsynth::server

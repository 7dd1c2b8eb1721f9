// Tested by tests/server/coanalysis_api_test.cpp (valid and invalid coanalyze request bodies).
#include "server/coanalysis_request.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "server/http_json.h"

namespace partsynth::server {
namespace {

using nlohmann::json;

/// Largest segment / cluster count a request may ask for (beyond it the spectral methods only
/// burn time; a shape with fewer faces is reduced to its face count by the engine).
constexpr int k_max_count = 1000;

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// body[field] as one of `names`. @throws HttpError 400.
std::string name_field(const json& body, const std::string& field,
                       const std::vector<std::string>& names) {
  const json& v = body[field];
  if (!v.is_string())
    throw HttpError(400, "'" + field + "' must be a string: one of " + joined(names));
  const std::string s = v.get<std::string>();
  if (std::find(names.begin(), names.end(), s) == names.end())
    throw HttpError(
        400, "'" + field + "': unknown algorithm '" + s + "' (one of " + joined(names) + ")");
  return s;
}

/// body[field] as an integer in [lo, k_max_count]. @throws HttpError 400.
int count_field(const json& body, const std::string& field, int lo) {
  const json& v = body[field];
  if (!v.is_number_integer() || v.get<long>() < lo || v.get<long>() > k_max_count)
    throw HttpError(400, "'" + field + "' must be an integer from " + std::to_string(lo) + " to " +
                             std::to_string(k_max_count) + ", got " + v.dump());
  return v.get<int>();
}

bool bool_field(const json& body, const std::string& field) {
  const json& v = body[field];
  if (!v.is_boolean())
    throw HttpError(400, "'" + field + "' must be true or false, got " + v.dump());
  return v.get<bool>();
}

}  // namespace

std::map<std::string, double> parse_feature_weights(const json& weights, const std::string& field) {
  if (!weights.is_object())
    throw HttpError(400, "'" + field + "' must be an object {\"feature\": weight} (features: " +
                             joined(feature_names()) + ")");
  const auto& known = feature_names();
  std::map<std::string, double> out;
  for (auto it = weights.begin(); it != weights.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) == known.end())
      throw HttpError(400, "'" + field + "': unknown feature '" + it.key() +
                               "' (features: " + joined(known) + ")");
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()) ||
        it.value().get<double>() < 0)
      throw HttpError(400, "'" + field + "." + it.key() +
                               "' must be a number >= 0 (0 disables), got " + it.value().dump());
    out[it.key()] = it.value().get<double>();
  }
  return out;
}

CoanalysisOptions parse_coanalysis_request(const json& body, const Eigen::Vector3d& up) {
  if (!body.is_object()) throw HttpError(400, "the body must be a JSON object");
  static const std::set<std::string> fields{"kind",     "segment", "segments", "cluster",
                                            "clusters", "refine",  "weights",  "keep_names"};
  for (auto it = body.begin(); it != body.end(); ++it)
    if (!fields.count(it.key()))
      throw HttpError(400, "unknown field '" + it.key() +
                               "' (fields: kind, segment, segments, cluster, clusters, "
                               "refine, weights, keep_names)");
  CoanalysisOptions o;
  o.features.up = up;
  if (body.contains("segment"))
    o.segmentation = name_field(body, "segment", segmentation_algorithm_names());
  if (body.contains("segments")) o.segments = count_field(body, "segments", 1);
  if (body.contains("cluster"))
    o.clustering = name_field(body, "cluster", clustering_algorithm_names());
  if (body.contains("clusters")) {
    // A count, or "auto": the eigengap estimate (`coanalyze --clusters auto`).
    if (body["clusters"] == "auto")
      o.auto_clusters = true;
    else
      o.clusters = count_field(body, "clusters", 1);
  }
  if (body.contains("refine")) o.refine = bool_field(body, "refine");
  if (body.contains("keep_names")) o.keep_names = bool_field(body, "keep_names");
  // Given weights replace the defaults (coanalysis_feature_weights()) feature by feature.
  if (body.contains("weights"))
    for (const auto& [name, w] : parse_feature_weights(body["weights"]))
      o.features.weights[name] = w;
  if (o.features.enabled_names().empty())
    throw HttpError(400, "'weights': every feature has weight 0; enable at least one");
  return o;
}

}  // namespace partsynth::server

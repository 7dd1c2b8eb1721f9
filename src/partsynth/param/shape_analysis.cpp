#include "partsynth/param/shape_analysis.h"

#include <cmath>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"
#include "partsynth/graph/build_shape_graph.h"
#include "partsynth/graph/graph_json.h"
#include "partsynth/param/analyze_database.h"

namespace partsynth {

ShapeAnalysis analyze_shape(const Shape& shape, const AnalysisOptions& options) {
  ShapeAnalysis a;
  a.graph = build_shape_graph(shape, options.graph_options());
  a.features = edge_features(a.graph, options.features);
  return a;
}

std::string shape_analysis_settings_hash(const AnalysisOptions& options) {
  return Hasher().str(options.shape_cache_key()).hex();
}

std::string first_non_finite(const nlohmann::json& j, const std::string& at) {
  if (j.is_number_float()) return std::isfinite(j.get<double>()) ? "" : (at.empty() ? "/" : at);
  if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) {
      std::string found = first_non_finite(j[i], at + "/" + std::to_string(i));
      if (!found.empty()) return found;
    }
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      std::string found = first_non_finite(it.value(), at + "/" + it.key());
      if (!found.empty()) return found;
    }
  }
  return "";
}

std::string encode_shape_analysis(const std::string& name, const ShapeAnalysis& a) {
  nlohmann::json feats = nlohmann::json::array();
  for (const auto& v : a.features) feats.push_back({v[0], v[1], v[2], v[3]});
  const nlohmann::json result = {{"graph", graph_to_json(a.graph)}, {"features", feats}};
  const std::string bad = first_non_finite(result);
  if (!bad.empty())
    throw InputError(name, "analysis result " + bad,
                     "the shape's graph or edge features came out NaN or infinite (its "
                     "geometry is degenerate); nothing was stored — fix or remove the shape");
  return result.dump();
}

ShapeAnalysis decode_shape_analysis(const std::string& blob) {
  nlohmann::json j;
  JsonProblem problem;
  if (!try_parse_bounded_json(blob, j, problem))
    throw StoreError("stored graph is not valid JSON: " + problem.message);
  ShapeAnalysis a;
  try {
    a.graph = graph_from_json(j.at("graph"));
    for (const auto& v : j.at("features")) {
      const auto x = v.get<std::vector<double>>();
      if (x.size() != 4) throw StoreError("stored features: expected 4 values per edge");
      a.features.emplace_back(x[0], x[1], x[2], x[3]);
    }
  } catch (const nlohmann::json::exception& e) {
    throw StoreError(std::string("stored graph has an unexpected structure: ") + e.what());
  }
  if (a.features.size() != a.graph.adjacency.size())
    throw StoreError("stored features: edge count mismatch");
  return a;
}

bool has_shape_analysis(const Database& db, const Database::ShapeRow& row,
                        const AnalysisOptions& options) {
  const auto blob = db.get_result(k_graph_stage, row.name, shape_analysis_settings_hash(options),
                                  row.content_hash);
  if (!blob) return false;
  try {
    decode_shape_analysis(*blob);
    return true;
  } catch (const StoreError&) {
    return false;  // recomputed, as analyze_database does
  }
}

void store_shape_analysis(Database& db, const Database::ShapeRow& row,
                          const AnalysisOptions& options, const std::string& blob) {
  try {
    decode_shape_analysis(blob);
  } catch (const StoreError& e) {
    throw InputError(row.name, "analysis result", e.what());
  }
  db.put_result(k_graph_stage, row.name, shape_analysis_settings_hash(options), row.content_hash,
                blob);
}

}  // namespace partsynth

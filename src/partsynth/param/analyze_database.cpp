#include "partsynth/param/analyze_database.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"
#include "partsynth/graph/build_shape_graph.h"
#include "partsynth/graph/graph_json.h"
#include "partsynth/param/relation_json.h"

namespace partsynth {
namespace {

constexpr int k_batch = 32;

std::string settings_hash(const std::string& key) { return Hasher().str(key).hex(); }

/// Hash over every shape's content hash: the relations are valid for exactly this collection.
std::string collection_hash(const std::vector<Database::ShapeRow>& rows) {
  Hasher h;
  for (const auto& r : rows) h.str(r.name).str(r.content_hash);
  return h.hex();
}

/// JSON pointer of the first NaN or infinite number in `j` ("" when every number is finite).
/// JSON has no such numbers: nlohmann would write them as null, which no later read accepts.
std::string first_non_finite(const nlohmann::json& j, const std::string& at = "") {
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

nlohmann::json shape_result(const ShapeGraph& g, const std::vector<Eigen::Vector4d>& x) {
  nlohmann::json feats = nlohmann::json::array();
  for (const auto& v : x) feats.push_back({v[0], v[1], v[2], v[3]});
  return {{"graph", graph_to_json(g)}, {"features", feats}};
}

void parse_shape_result(const std::string& blob, ShapeGraph& g, std::vector<Eigen::Vector4d>& x) {
  nlohmann::json j;
  JsonProblem problem;
  if (!try_parse_bounded_json(blob, j, problem))
    throw StoreError("stored graph is not valid JSON: " + problem.message);
  try {
    g = graph_from_json(j.at("graph"));
    x.clear();
    for (const auto& v : j.at("features")) {
      const auto a = v.get<std::vector<double>>();
      if (a.size() != 4) throw StoreError("stored features: expected 4 values per edge");
      x.emplace_back(a[0], a[1], a[2], a[3]);
    }
  } catch (const nlohmann::json::exception& e) {
    throw StoreError(std::string("stored graph has an unexpected structure: ") + e.what());
  }
  if (x.size() != g.adjacency.size()) throw StoreError("stored features: edge count mismatch");
}

}  // namespace

AnalyzeReport analyze_database(Database& db, const AnalysisOptions& options, Progress* progress) {
  AnalyzeReport report;
  const auto rows = db.list_shapes();
  const std::string shash = settings_hash(options.shape_cache_key());
  const GraphOptions graph_options = options.graph_options();
  const int n = static_cast<int>(rows.size());
  CollectionAnalysis analysis;
  analysis.graphs.resize(n);
  analysis.features.resize(n);

  for (int start = 0; start < n; start += k_batch) {
    const int end = std::min(n, start + k_batch);
    std::vector<int> todo;
    std::vector<Shape> shapes(end - start);
    for (int i = start; i < end; ++i) {
      auto blob = db.get_result(k_graph_stage, rows[i].name, shash, rows[i].content_hash);
      if (blob) {
        try {
          parse_shape_result(*blob, analysis.graphs[i], analysis.features[i]);
          ++report.reused;
          if (progress) progress->tick();
          continue;
        } catch (const StoreError&) {
          // A stored result that cannot be read is recomputed.
        }
      }
      shapes[i - start] = db.load_shape(rows[i].name);
      todo.push_back(i);
    }
    tbb::parallel_for(size_t(0), todo.size(), [&](size_t t) {
      const int i = todo[t];
      const Shape& shape = shapes[i - start];
      analysis.graphs[i] = build_shape_graph(shape, graph_options);
      analysis.features[i] = edge_features(analysis.graphs[i], options.features);
      if (progress) progress->tick();
    });
    if (!todo.empty()) {
      std::vector<std::string> blobs;
      for (int i : todo) {
        const nlohmann::json result = shape_result(analysis.graphs[i], analysis.features[i]);
        const std::string bad = first_non_finite(result);
        if (!bad.empty())
          throw InputError(rows[i].name, "analysis result " + bad,
                           "the shape's graph or edge features came out NaN or infinite (its "
                           "geometry is degenerate); nothing was stored — fix or remove the shape");
        blobs.push_back(result.dump());
      }
      db.transaction([&] {
        for (size_t t = 0; t < todo.size(); ++t)
          db.put_result(k_graph_stage, rows[todo[t]].name, shash, rows[todo[t]].content_hash,
                        blobs[t]);
      });
      report.computed += static_cast<int>(todo.size());
    }
  }
  for (int i = 0; i < n; ++i)
    for (const std::string& note : analysis.graphs[i].notes)
      report.notes.push_back(rows[i].name + ": " + note);

  analysis.relations = fit_relations(analysis.graphs, analysis.features, options.relations);
  const LabelSet labels = db.labels();
  nlohmann::json rel = {{"standardized", options.relations.standardized},
                        {"min_variance", options.relations.min_variance},
                        {"shape_settings", shash},
                        {"shapes", nlohmann::json::array()},
                        {"relations", nlohmann::json::array()}};
  for (const auto& r : rows) rel["shapes"].push_back(r.name);
  for (const Relation& r : analysis.relations) {
    rel["relations"].push_back(relation_to_json(r, &labels));
    if (r.mode == ParameterMode::none && r.label_a < labels.size() && r.label_b < labels.size())
      report.notes.push_back("relation " + labels.names[r.label_a] + "-" +
                             labels.names[r.label_b] + ": not explorable (" + r.note + ")");
  }
  const std::string bad = first_non_finite(rel);
  if (!bad.empty())
    throw NumericalError("relation fitting produced a non-finite value at " + bad +
                         " from finite features; nothing was stored");
  db.transaction([&] {
    db.put_result(k_relations_stage, "", shash, collection_hash(rows), rel.dump());
    db.set_meta("analysis_settings", shash);
    // The same settings as text, for provenance (export's GLB extras): the per-shape cache key
    // and the relation fitting's options.
    db.set_meta("analysis_options", options.shape_cache_key() + " standardized=" +
                                        (options.relations.standardized ? "1" : "0") +
                                        " min_variance=" + rel["min_variance"].dump());
  });
  return report;
}

StoredAnalysis read_analysis(const Database& db) {
  StoredAnalysis out;
  const auto rows = db.list_shapes();
  const std::string where = db.path().string();
  // analyze records the settings hash it used in the meta table; the relations record which
  // per-shape settings and which shapes they were computed with.
  const auto shash = db.meta("analysis_settings");
  if (!shash) {
    out.message = where + ": not analyzed yet (run `partsynth analyze`)";
    return out;
  }
  out.status = AnalysisStatus::stale;
  const std::optional<std::string> blob =
      db.get_result(k_relations_stage, "", *shash, collection_hash(rows));
  if (!blob) {
    out.message = where + ": the analysis is out of date (shapes changed); run `partsynth analyze`";
    return out;
  }
  nlohmann::json rel;
  JsonProblem problem;
  if (!try_parse_bounded_json(*blob, rel, problem))
    throw StoreError(where + ": stored relations are not valid JSON: " + problem.message +
                     " (run `partsynth analyze`)");
  CollectionAnalysis a;
  a.standardized = rel.at("standardized");
  for (const auto& r : rel.at("relations")) a.relations.push_back(relation_from_json(r));
  a.shape_names.reserve(rows.size());
  a.graphs.resize(rows.size());
  a.features.resize(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    a.shape_names.push_back(rows[i].name);
    const auto g = db.get_result(k_graph_stage, rows[i].name, *shash, rows[i].content_hash);
    if (!g) {
      out.message = where + ": shape " + rows[i].name + " not analyzed (run `partsynth analyze`)";
      return out;
    }
    parse_shape_result(*g, a.graphs[i], a.features[i]);
  }
  out.status = AnalysisStatus::current;
  out.analysis = std::move(a);
  return out;
}

CollectionAnalysis load_analysis(const Database& db) {
  StoredAnalysis stored = read_analysis(db);
  if (!stored.analysis) throw UsageError(stored.message);
  return std::move(*stored.analysis);
}

}  // namespace partsynth

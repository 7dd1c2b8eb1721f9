#include "partsynth/param/analyze_database.h"

#include <tbb/parallel_for.h>

#include <nlohmann/json.hpp>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/coordinate_range.h"
#include "partsynth/core/error.h"
#include "partsynth/param/relation_json.h"
#include "partsynth/param/shape_analysis.h"

namespace partsynth {
namespace {

constexpr int k_batch = 32;

/// Hash over every shape's content hash: the relations are valid for exactly this collection.
std::string collection_hash(const std::vector<Database::ShapeRow>& rows) {
  Hasher h;
  for (const auto& r : rows) h.str(r.name).str(r.content_hash);
  return h.hex();
}

}  // namespace

AnalyzeReport analyze_database(Database& db, const AnalysisOptions& options, Progress* progress) {
  AnalyzeReport report;
  const auto rows = db.list_shapes();
  const std::string shash = shape_analysis_settings_hash(options);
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
          ShapeAnalysis a = decode_shape_analysis(*blob);
          analysis.graphs[i] = std::move(a.graph);
          analysis.features[i] = std::move(a.features);
          ++report.reused;
          if (progress) progress->tick();
          continue;
        } catch (const StoreError&) {
          // A stored result that cannot be read is recomputed.
        }
      }
      shapes[i - start] = db.load_shape(rows[i].name);
      // Refused before any arithmetic: a database written before the range was enforced may
      // hold such a vertex, and its bounding box would overflow to infinity.
      const Eigen::MatrixXd& V = shapes[i - start].mesh.V;
      if (const int v = first_vertex_out_of_range(V); v >= 0)
        throw InputError(
            rows[i].name, "vertex " + std::to_string(v),
            coordinate_range_problem(V, v) + "; nothing was stored — fix or remove the shape");
      todo.push_back(i);
    }
    tbb::parallel_for(size_t(0), todo.size(), [&](size_t t) {
      const int i = todo[t];
      const Shape& shape = shapes[i - start];
      ShapeAnalysis a = analyze_shape(shape, options);
      analysis.graphs[i] = std::move(a.graph);
      analysis.features[i] = std::move(a.features);
      if (progress) progress->tick();
    });
    if (!todo.empty()) {
      std::vector<std::string> blobs;
      for (int i : todo)
        blobs.push_back(
            encode_shape_analysis(rows[i].name, {analysis.graphs[i], analysis.features[i]}));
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
      report.notes.push_back("relation " + labels.names[r.label_a] + "-" + labels.names[r.label_b] +
                             ": not explorable (" + r.note + ")");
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

namespace {

/// The relations of the current analysis (StoredAnalysis::analysis without the graphs), or the
/// reason there is none (status and message). `shash` receives the per-shape settings hash the
/// graphs were stored with.
StoredAnalysis read_relations(const Database& db, const std::vector<Database::ShapeRow>& rows,
                              std::string& shash) {
  StoredAnalysis out;
  const std::string where = db.path().string();
  // analyze records the settings hash it used in the meta table; the relations record which
  // per-shape settings and which shapes they were computed with.
  const auto stored_hash = db.meta("analysis_settings");
  if (!stored_hash) {
    out.message = where + ": not analyzed yet (run `partsynth analyze`)";
    return out;
  }
  shash = *stored_hash;
  out.status = AnalysisStatus::stale;
  const std::optional<std::string> blob =
      db.get_result(k_relations_stage, "", shash, collection_hash(rows));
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
  for (const auto& r : rows) a.shape_names.push_back(r.name);
  out.status = AnalysisStatus::current;
  out.analysis = std::move(a);
  return out;
}

}  // namespace

const char* analysis_status_name(AnalysisStatus status) {
  switch (status) {
    case AnalysisStatus::current:
      return "current";
    case AnalysisStatus::stale:
      return "stale";
    case AnalysisStatus::not_analyzed:
      break;
  }
  return "not_analyzed";
}

StoredAnalysis read_analysis(const Database& db) {
  const auto rows = db.list_shapes();
  std::string shash;
  StoredAnalysis out = read_relations(db, rows, shash);
  if (!out.analysis) return out;
  CollectionAnalysis& a = *out.analysis;
  a.graphs.resize(rows.size());
  a.features.resize(rows.size());
  // Read on this thread (a Database is not thread-safe), parsed in parallel: at 10,000 shapes
  // the JSON parsing is most of the time.
  std::vector<std::string> blobs(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    auto g = db.get_result(k_graph_stage, rows[i].name, shash, rows[i].content_hash);
    if (!g) {
      out.status = AnalysisStatus::stale;
      out.message = db.path().string() + ": shape " + rows[i].name +
                    " not analyzed (run `partsynth analyze`)";
      out.analysis.reset();
      return out;
    }
    blobs[i] = std::move(*g);
  }
  tbb::parallel_for(size_t(0), rows.size(), [&](size_t i) {
    ShapeAnalysis sa = decode_shape_analysis(blobs[i]);
    a.graphs[i] = std::move(sa.graph);
    a.features[i] = std::move(sa.features);
    std::string().swap(blobs[i]);
  });
  return out;
}

CollectionAnalysis load_analysis(const Database& db) {
  StoredAnalysis stored = read_analysis(db);
  if (!stored.analysis) throw UsageError(stored.message);
  return std::move(*stored.analysis);
}

CollectionAnalysis load_relations(const Database& db) {
  std::string shash;
  StoredAnalysis stored = read_relations(db, db.list_shapes(), shash);
  if (!stored.analysis) throw UsageError(stored.message);
  return std::move(*stored.analysis);
}

}  // namespace partsynth

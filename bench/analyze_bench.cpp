// Speed of the whole parameterization stage (issue 3): part graphs, contacts, symmetries,
// spatial features and relation PCA, in faces per second, with peak memory.
#include <benchmark/benchmark.h>

#include <tbb/parallel_for.h>

#include "bench_support.h"
#include "partsynth/graph/build_shape_graph.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/param/collection_analysis.h"
#include "partsynth/store/import_collection.h"

using namespace partsynth;

namespace {

/// In memory: graphs in parallel over shapes, then the relations.
void analyze_in_memory(benchmark::State& state, const Collection& c) {
  const long faces = bench::total_faces(c);
  for (auto _ : state) {
    std::vector<ShapeGraph> graphs(c.shapes.size());
    std::vector<std::vector<Eigen::Vector4d>> features(c.shapes.size());
    tbb::parallel_for(size_t(0), c.shapes.size(), [&](size_t i) {
      graphs[i] = build_shape_graph(c.shapes[i]);
      features[i] = edge_features(graphs[i]);
    });
    auto relations = fit_relations(graphs, features);
    benchmark::DoNotOptimize(relations);
  }
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["faces_per_s"] =
      benchmark::Counter(static_cast<double>(faces), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_rss_MiB"] = bench::peak_rss_mib();
}

/// Through the database, as `partsynth analyze` runs it on a freshly imported collection
/// (stored graphs cleared each time so every shape is computed).
void analyze_database_bench(benchmark::State& state, const Collection& c, const char* name) {
  const auto path = bench::scratch(name);
  std::filesystem::remove(path);
  {
    Database db = Database::create_or_open(path);
    import_collection(db, c);
  }
  const long faces = bench::total_faces(c);
  Database db = Database::open(path);
  for (auto _ : state) {
    state.PauseTiming();
    db.clear_results(k_graph_stage);
    state.ResumeTiming();
    auto report = analyze_database(db, AnalysisOptions{});
    benchmark::DoNotOptimize(report);
  }
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["faces_per_s"] =
      benchmark::Counter(static_cast<double>(faces), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_rss_MiB"] = bench::peak_rss_mib();
}

void BM_AnalyzeSampleChairs400(benchmark::State& state) {
  static const Collection c = bench::sample_chairs(400);
  analyze_in_memory(state, c);
}

void BM_AnalyzeRealChairs(benchmark::State& state) {
  static const Collection c = bench::real_chairs();
  if (c.shapes.empty()) return state.SkipWithError("coseg-chairs not found");
  analyze_in_memory(state, c);
}

void BM_AnalyzeDatabaseSampleChairs400(benchmark::State& state) {
  static const Collection c = bench::sample_chairs(400);
  analyze_database_bench(state, c, "analyze400.psdb");
}

void BM_AnalyzeDatabaseRealChairs(benchmark::State& state) {
  static const Collection c = bench::real_chairs();
  if (c.shapes.empty()) return state.SkipWithError("coseg-chairs not found");
  analyze_database_bench(state, c, "analyze23.psdb");
}

}  // namespace

BENCHMARK(BM_AnalyzeSampleChairs400)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AnalyzeRealChairs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AnalyzeDatabaseSampleChairs400)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AnalyzeDatabaseRealChairs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();

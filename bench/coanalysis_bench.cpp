// Speed of the co-analysis stage (issue 6): the whole co-analysis of the 23 COSEG chairs from
// raw meshes (features, segmentation, clustering, refinement), and its steps separately.
#include <benchmark/benchmark.h>

#include <chrono>

#include "bench_support.h"
#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/coanalysis/evaluation/labeling_accuracy.h"

using namespace partsynth;

namespace {

/// The chairs without their labels, and the ground truth aside.
struct Chairs {
  std::vector<Shape> raw;
  std::vector<std::vector<int>> truth;
};

const Chairs& chairs() {
  static const Chairs c = [] {
    Chairs out;
    const Collection col = bench::real_chairs();
    for (const Shape& s : col.shapes) {
      out.truth.emplace_back(s.labels.data(), s.labels.data() + s.labels.size());
      out.raw.push_back(s);
      out.raw.back().labels.setConstant(-1);
    }
    return out;
  }();
  return c;
}

/// The settings of tests/coanalysis/clustering/coseg_chairs_test.cpp: the defaults.
CoanalysisOptions chair_options(bool refine) {
  CoanalysisOptions o;
  o.refine = refine;
  return o;
}

long faces_of(const std::vector<Shape>& shapes) {
  long n = 0;
  for (const Shape& s : shapes) n += s.num_faces();
  return n;
}

/// Everything from raw meshes to refined labels, in memory; reports the accuracy too.
void BM_CoanalysisRealChairs(benchmark::State& state) {
  const Chairs& c = chairs();
  if (c.raw.empty()) {
    state.SkipWithError("coseg-chairs dataset not found");
    return;
  }
  const CoanalysisOptions o = chair_options(state.range(0) != 0);
  double accuracy = 0, features_s = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto features = compute_collection_features(c.raw, o.features);
    features_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const CoanalysisResult r = coanalyze_shapes(c.raw, std::move(features), o);
    accuracy = labeling_accuracy(collection_face_areas(c.raw), r.labels, c.truth).overall;
    benchmark::DoNotOptimize(accuracy);
  }
  state.counters["faces"] = static_cast<double>(faces_of(c.raw));
  state.counters["accuracy"] = accuracy;
  state.counters["features_s"] = features_s;
  state.counters["peak_rss_MiB"] = bench::peak_rss_mib();
}
BENCHMARK(BM_CoanalysisRealChairs)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("refine")
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

/// Clustering and refinement alone (features and segments computed once beforehand): the part a
/// user re-runs while tuning k, weights and smoothness.
void BM_ClusterRefineRealChairs(benchmark::State& state) {
  const Chairs& c = chairs();
  if (c.raw.empty()) {
    state.SkipWithError("coseg-chairs dataset not found");
    return;
  }
  const CoanalysisOptions o = chair_options(true);
  const auto features = compute_collection_features(c.raw, o.features);
  const auto segments = segment_shapes(c.raw, o);
  for (auto _ : state) {
    auto r = cluster_and_refine(c.raw, features, segments, o);
    benchmark::DoNotOptimize(r);
  }
  state.counters["faces"] = static_cast<double>(faces_of(c.raw));
}
BENCHMARK(BM_ClusterRefineRealChairs)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();

// Remix benchmark (issue 19, docs/REMIX.md): 100 kept shapes from the 400 built-in chairs (seed 1,
// the default options: every check of every candidate evaluated), and the 23 COSEG chairs when
// ../shared/datasets is there. The collection is analyzed once, outside the timing; the timing is
// run_remix (targets, best fits, exchanges, checks) without writing files. The share of candidates
// passing each check is reported as counters.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "partsynth/explore/collection_context.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/param/analyze_collection.h"
#include "partsynth/sample/generate.h"
#include "partsynth/synth/remix/remix.h"

namespace {

using namespace partsynth;

std::shared_ptr<const CollectionContext> context_of(Collection c) {
  CollectionAnalysis a = analyze_collection(c);
  return std::make_shared<const CollectionContext>(
      make_collection_context(std::move(c), std::move(a)));
}

void run(benchmark::State& state, const std::shared_ptr<const CollectionContext>& ctx, int count) {
  RemixOptions o;
  o.count = count;
  RemixResult r;
  for (auto _ : state) r = run_remix(ctx, o);
  state.counters["kept"] = r.stats.kept;
  state.counters["candidates"] = r.stats.candidates;
  state.counters["built"] = r.stats.built;
  for (size_t c = 0; c < remix_check_names().size(); ++c)
    state.counters[remix_check_names()[c]] =
        r.stats.built > 0 ? static_cast<double>(r.stats.passed[c]) / r.stats.built : 0.0;
}

void BM_RemixChairs400Keep100(benchmark::State& state) {
  static const auto ctx = [] {
    sample::SampleOptions o;
    o.count = 400;
    return context_of(sample::generate_collection(sample::Family::chairs, o));
  }();
  run(state, ctx, 100);
}
BENCHMARK(BM_RemixChairs400Keep100)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_RemixCosegChairsKeep20(benchmark::State& state) {
  const char* env = std::getenv("PARTSYNTH_DATASETS");
  const std::filesystem::path dir =
      std::filesystem::path(env ? env : PARTSYNTH_DATASETS_DEFAULT) / "coseg-chairs";
  if (!std::filesystem::exists(dir)) {
    state.SkipWithError("coseg-chairs not found (set PARTSYNTH_DATASETS)");
    return;
  }
  static const auto ctx = [&] {
    ImportOptions opt;
    opt.label_names_csv = dir / "labels.csv";
    return context_of(read_collection(dir, opt));
  }();
  run(state, ctx, 20);
}
BENCHMARK(BM_RemixCosegChairsKeep20)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

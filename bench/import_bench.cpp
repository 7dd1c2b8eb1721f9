// Import speed (issue 2): reading a collection folder and writing it into a fresh database,
// in faces per second, for the 23 real COSEG chairs and 400 sample chairs.
#include <benchmark/benchmark.h>

#include "bench_support.h"
#include "partsynth/io/write_sample_folder.h"
#include "partsynth/store/database.h"
#include "partsynth/store/import_collection.h"

using namespace partsynth;

namespace {

void import_folder(benchmark::State& state, const std::filesystem::path& folder,
                   const std::filesystem::path& csv) {
  ImportOptions opt;
  opt.label_names_csv = csv;
  long faces = 0;
  for (auto _ : state) {
    const auto db_path = bench::scratch("import.psdb");
    std::filesystem::remove(db_path);
    std::filesystem::remove(db_path.string() + "-wal");
    std::filesystem::remove(db_path.string() + "-shm");
    Collection c = read_collection(folder, opt);
    Database db = Database::create_or_open(db_path);
    import_collection(db, c);
    faces = bench::total_faces(c);
    benchmark::DoNotOptimize(faces);
  }
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["faces_per_s"] =
      benchmark::Counter(static_cast<double>(faces), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_ImportRealChairs(benchmark::State& state) {
  if (!std::filesystem::exists(bench::coseg_chairs_dir())) {
    state.SkipWithError("../shared/datasets/coseg-chairs not found");
    return;
  }
  import_folder(state, bench::coseg_chairs_dir(), bench::coseg_chairs_dir() / "labels.csv");
}

void BM_ImportSampleChairs400(benchmark::State& state) {
  static const auto folder = [] {
    auto dir = bench::scratch("chairs400");
    write_sample_folder(dir, bench::sample_chairs(400), true);
    return dir;
  }();
  import_folder(state, folder, {});
}

}  // namespace

BENCHMARK(BM_ImportRealChairs)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ImportSampleChairs400)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();

// Co-analysis features (thesis §4.2.1): our Embree SDF against CGAL::sdf_values (same mesh, 25
// rays, 120° cone) on a ~10k- and a ~50k-face chair, speed ratio and Pearson correlation; and
// all seven features of a 10k-face chair. Results: docs/BENCHMARKS.md "Co-analysis features".
//
//   build/bench/features_bench [--benchmark_repetitions=5] [--sdf_correlation_all]
//
// --sdf_correlation_all: before the rest, our SDF against CGAL's on every COSEG chair (Pearson r
// of the postprocessed and of the raw fields, per chair, then the minimum, median and count
// >= 0.9) — CGAL takes ~25 s for the 23 chairs.
//
// Before the Google Benchmark table, a summary (medians of repeated runs) is printed:
// CGAL (single-threaded, as CGAL is) vs ours on 1 and on 2 threads, wall clock, and the CPU-time
// ratio on 1 thread (steadier on a loaded machine).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "../tests/coanalysis/features/cgal_sdf_peer.h"  // the one CGAL translation unit here
#include "bench_support.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/features/sdf.h"
#include "partsynth/io/mesh_file.h"

namespace partsynth::bench {
namespace {

/// Midpoint subdivision (each triangle into 4, same surface): 4× the faces.
Mesh subdivide(const Mesh& m) {
  std::map<std::pair<int, int>, int> mid;
  std::vector<Eigen::RowVector3d> V;
  for (int i = 0; i < m.V.rows(); ++i) V.push_back(m.V.row(i));
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    V.push_back(0.5 * (V[a] + V[b]));
    return mid[key] = static_cast<int>(V.size()) - 1;
  };
  Mesh out;
  out.F.resize(4 * m.F.rows(), 3);
  for (int f = 0; f < m.F.rows(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    out.F.row(4 * f) << a, ab, ca;
    out.F.row(4 * f + 1) << b, bc, ab;
    out.F.row(4 * f + 2) << c, ca, bc;
    out.F.row(4 * f + 3) << ab, bc, ca;
  }
  out.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (size_t i = 0; i < V.size(); ++i) out.V.row(static_cast<Eigen::Index>(i)) = V[i];
  return out;
}

struct Meshes {
  Mesh m10k, m50k;
  std::string name10k, name50k;
};

/// ~10k faces: COSEG chair 9 (10,704 faces). ~50k: PSB chair 77 (13,170 faces; psb.tar.xz
/// unpacked, folder in $PARTSYNTH_PSB_SHAPES) midpoint-subdivided to 52,680 faces, else COSEG
/// chair 12 subdivided (37,760). The built-in sample chairs when the datasets are absent.
const Meshes& meshes() {
  static const Meshes m = [] {
    Meshes r;
    const auto dir = coseg_chairs_dir() / "shapes";
    if (std::filesystem::exists(dir / "9.off") && std::filesystem::exists(dir / "12.off")) {
      r.m10k = read_mesh_file(dir / "9.off").shape.mesh;
      r.name10k = "coseg 9.off";
      const char* psb = std::getenv("PARTSYNTH_PSB_SHAPES");
      const std::filesystem::path p77 = psb ? std::filesystem::path(psb) / "77.off" : "";
      if (psb && std::filesystem::exists(p77)) {
        r.m50k = subdivide(read_mesh_file(p77).shape.mesh);
        r.name50k = "psb 77.off subdivided";
      } else {
        r.m50k = subdivide(read_mesh_file(dir / "12.off").shape.mesh);
        r.name50k = "coseg 12.off subdivided";
      }
    } else {
      const Collection c = sample_chairs(2);
      r.m10k = c.shapes[0].mesh;
      r.m50k = subdivide(subdivide(c.shapes[1].mesh));
      r.name10k = r.name50k = "sample chair";
    }
    return r;
  }();
  return m;
}

double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// CPU time of the whole process (all threads), in seconds.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Median wall-clock time of `runs` calls of f; `cpu` (optional) gets the median process CPU
/// time of the same calls (on a loaded machine, less disturbed by other processes than the wall
/// clock).
double median_seconds(int runs, const std::function<void()>& f, double* cpu = nullptr) {
  std::vector<double> t, c;
  for (int i = 0; i < runs; ++i) {
    const double c0 = cpu_seconds();
    t.push_back(seconds(f));
    c.push_back(cpu_seconds() - c0);
  }
  std::sort(t.begin(), t.end());
  std::sort(c.begin(), c.end());
  if (cpu) *cpu = c[c.size() / 2];
  return t[t.size() / 2];
}

/// Pearson r of our SDF with CGAL's (25 rays, 120°): both postprocessed (our sdf_feature,
/// CGAL's sdf_values default) and both raw (no smoothing; faces without a CGAL value left out).
std::pair<double, double> correlations(const Mesh& mesh, peer::CgalMesh& sm,
                                       const std::vector<int>& face_of,
                                       const std::vector<double>& cgal_raw) {
  const std::vector<double> cgal_post = peer::cgal_sdf(sm, 25, 120, true);
  SdfOptions raw;
  raw.smooth = false;
  return {peer::sdf_correlation(sdf_feature(mesh, SdfOptions{}), cgal_post, face_of),
          peer::sdf_correlation(sdf_feature(mesh, raw), cgal_raw, face_of)};
}

void summary(const Mesh& mesh, const std::string& name, int cgal_runs) {
  std::vector<int> face_of;
  peer::CgalMesh sm = peer::to_cgal(mesh, face_of);
  std::vector<double> theirs;
  double c_cgal = 0, c1 = 0;
  const double t_cgal = median_seconds(
      cgal_runs, [&] { theirs = peer::cgal_sdf(sm, 25, 120); }, &c_cgal);
  Eigen::VectorXd ours;
  double t1 = 0, t2 = 0;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    t1 = median_seconds(
        5,
        [&] {
          ours = sdf_feature(mesh, {25, 120});
        },
        &c1);
  }
  t2 = median_seconds(5, [&] { ours = sdf_feature(mesh, {25, 120}); });
  const auto [r_post, r_raw] = correlations(mesh, sm, face_of, theirs);
  std::printf(
      "SDF %-26s %6d faces: CGAL %.3f s | ours 1 thread %.4f s (%.1fx) | 2 threads %.4f s "
      "(%.1fx) | CPU time CGAL %.3f s, ours 1 thread %.4f s (%.1fx) | Pearson r vs CGAL: "
      "postprocessed %.3f, raw %.3f\n",
      name.c_str(), mesh.num_faces(), t_cgal, t1, t_cgal / t1, t2, t_cgal / t2, c_cgal, c1,
      c_cgal / c1, r_post, r_raw);
}

/// Our SDF against CGAL's on every COSEG chair (see the file comment).
void correlation_all_chairs() {
  const auto dir = coseg_chairs_dir() / "shapes";
  if (!std::filesystem::exists(dir)) {
    std::printf("SDF correlation over the COSEG chairs: skipped (%s absent)\n", dir.c_str());
    return;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".off") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<double> post, raw;
  for (const auto& f : files) {
    const Mesh mesh = read_mesh_file(f).shape.mesh;
    std::vector<int> face_of;
    peer::CgalMesh sm = peer::to_cgal(mesh, face_of);
    const auto [p, r] = correlations(mesh, sm, face_of, peer::cgal_sdf(sm, 25, 120));
    post.push_back(p), raw.push_back(r);
    std::printf("SDF correlation %-8s %6d faces: postprocessed %.3f, raw %.3f\n",
                f.filename().c_str(), mesh.num_faces(), p, r);
  }
  if (files.empty()) return;
  for (std::vector<double>* v : {&post, &raw}) {
    std::sort(v->begin(), v->end());
    const auto at_least = std::count_if(v->begin(), v->end(), [](double x) { return x >= 0.9; });
    std::printf("SDF correlation over %zu COSEG chairs, %s: min %.3f, median %.3f, %ld >= 0.9\n",
                v->size(), v == &post ? "postprocessed" : "raw", v->front(), (*v)[v->size() / 2],
                static_cast<long>(at_least));
  }
}

void BM_SdfOurs(benchmark::State& state) {
  const Mesh& m = state.range(0) == 10 ? meshes().m10k : meshes().m50k;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<size_t>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(sdf_feature(m, {25, 120}));
  state.counters["faces"] = m.num_faces();
}
BENCHMARK(BM_SdfOurs)
    ->ArgNames({"kfaces", "threads"})
    ->Args({10, 1})
    ->Args({10, 2})
    ->Args({50, 1})
    ->Args({50, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SdfCgal(benchmark::State& state) {
  const Mesh& m = state.range(0) == 10 ? meshes().m10k : meshes().m50k;
  std::vector<int> face_of;
  peer::CgalMesh sm = peer::to_cgal(m, face_of);
  for (auto _ : state) benchmark::DoNotOptimize(peer::cgal_sdf(sm, 25, 120));
  state.counters["faces"] = m.num_faces();
}
BENCHMARK(BM_SdfCgal)
    ->ArgNames({"kfaces"})
    ->Arg(10)
    ->Arg(50)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_AllFeatures(benchmark::State& state) {
  const Mesh& m = meshes().m10k;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<size_t>(state.range(0)));
  Shape s;
  s.name = "chair";
  s.mesh = m;
  const std::vector<Shape> shapes{s};
  for (auto _ : state) benchmark::DoNotOptimize(compute_collection_features(shapes, {}));
  state.counters["faces"] = m.num_faces();
}
BENCHMARK(BM_AllFeatures)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// One feature at a time on the 10k mesh, 2 threads (where the time goes).
void BM_OneFeature(benchmark::State& state) {
  const char* names[] = {"agd", "gc", "cf", "sdf", "sc", "normal", "base"};
  FeatureOptions o;
  for (const char* n : names) o.weights[n] = 0;
  o.weights[names[state.range(0)]] = 1;
  state.SetLabel(names[state.range(0)]);
  for (auto _ : state) benchmark::DoNotOptimize(compute_shape_features(meshes().m10k, o));
}
BENCHMARK(BM_OneFeature)->DenseRange(0, 6)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace partsynth::bench

int main(int argc, char** argv) {
  using namespace partsynth::bench;
  bool all_chairs = false;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--sdf_correlation_all") {
      all_chairs = true;
      for (int j = i; j + 1 < argc; ++j) argv[j] = argv[j + 1];
      --argc;
      break;
    }
  benchmark::Initialize(&argc, argv);
  if (all_chairs) correlation_all_chairs();
  std::printf("features_bench: %u hardware threads\n", std::thread::hardware_concurrency());
  summary(meshes().m10k, meshes().name10k, 3);
  summary(meshes().m50k, meshes().name50k, 1);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

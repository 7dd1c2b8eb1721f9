// Individual segmentation speed (thesis §4.2.2): ncuts on meshes of about 10k and 55k faces.
// A smooth closed surface with bulges (concave waists between them) built in code, so the
// benchmark needs no data.
#include <cmath>
#include <numbers>

#include <benchmark/benchmark.h>

#include "partsynth/coanalysis/segmentation/segmentation_registry.h"

namespace {

/// A surface of revolution around z with four bulges, nu × nv quads → 2·nu·nv triangles
/// (plus the two pole fans).
partsynth::Shape bulgy_shape(int nu, int nv) {
  partsynth::Shape s;
  s.name = "bulges";
  const int nverts = nu * (nv - 1) + 2;
  s.mesh.V.resize(nverts, 3);
  for (int j = 1; j < nv; ++j) {
    const double t = double(j) / nv;  // 0..1 along the axis
    const double r =
        std::sin(std::numbers::pi * t) * (0.6 + 0.4 * std::abs(std::sin(4 * std::numbers::pi * t)));
    for (int i = 0; i < nu; ++i) {
      const double a = 2 * std::numbers::pi * i / nu;
      s.mesh.V.row((j - 1) * nu + i) << r * std::cos(a), r * std::sin(a), 4 * t;
    }
  }
  const int south = nverts - 2, north = nverts - 1;
  s.mesh.V.row(south) << 0, 0, 0;
  s.mesh.V.row(north) << 0, 0, 4;
  std::vector<Eigen::Vector3i> f;
  for (int j = 0; j + 1 < nv - 1; ++j)
    for (int i = 0; i < nu; ++i) {
      const int a = j * nu + i, b = j * nu + (i + 1) % nu, c = (j + 1) * nu + (i + 1) % nu,
                d = (j + 1) * nu + i;
      f.emplace_back(a, b, c);
      f.emplace_back(a, c, d);
    }
  for (int i = 0; i < nu; ++i) {
    f.emplace_back(south, (i + 1) % nu, i);
    f.emplace_back(north, (nv - 2) * nu + i, (nv - 2) * nu + (i + 1) % nu);
  }
  s.mesh.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t k = 0; k < f.size(); ++k)
    s.mesh.F.row(static_cast<Eigen::Index>(k)) = f[k].transpose();
  s.labels = Eigen::VectorXi::Constant(s.mesh.F.rows(), -1);
  s.components = Eigen::VectorXi::Zero(s.mesh.F.rows());
  return s;
}

void segment_bench(benchmark::State& state, const char* method) {
  const int nu = static_cast<int>(state.range(0)), nv = static_cast<int>(state.range(1));
  const partsynth::Shape shape = bulgy_shape(nu, nv);
  const auto algorithm = partsynth::make_segmentation_algorithm(method);
  for (auto _ : state) benchmark::DoNotOptimize(algorithm->segment(shape, 8));
  state.counters["faces"] = shape.num_faces();
}

void BM_ncuts(benchmark::State& state) { segment_bench(state, "ncuts"); }
void BM_ncuts_recursive(benchmark::State& state) { segment_bench(state, "ncuts-recursive"); }

// 70 × 72 → 9,940 faces; 160 × 172 → 54,720 faces.
BENCHMARK(BM_ncuts)->Args({70, 72})->Args({160, 172})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ncuts_recursive)->Args({70, 72})->Args({160, 172})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

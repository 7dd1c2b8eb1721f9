// Geometry stage benchmarks: OBB-tree build and tree-vs-tree intersection (thesis §4.3.1).
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Core>

#include "partsynth/geometry/obb_tree.h"

namespace {

struct SphereMesh {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
};

/// UV sphere with 2·slices·(stacks−1) faces.
SphereMesh uv_sphere(double r, int slices, int stacks, const Eigen::Vector3d& c) {
  SphereMesh m;
  const int rings = stacks - 1;
  m.V.resize(2 + rings * slices, 3);
  m.V.row(0) = (c + Eigen::Vector3d(0, 0, r)).transpose();
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      const double th = M_PI * (i + 1) / stacks, ph = 2.0 * M_PI * j / slices;
      m.V.row(1 + i * slices + j) =
          (c + r * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                   std::cos(th)))
              .transpose();
    }
  const int south = 1 + rings * slices;
  m.V.row(south) = (c - Eigen::Vector3d(0, 0, r)).transpose();
  m.F.resize(2 * slices * rings, 3);
  int f = 0;
  auto ring = [&](int i, int j) { return 1 + i * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) m.F.row(f++) << 0, ring(0, j), ring(0, j + 1);
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      m.F.row(f++) << ring(i, j), ring(i + 1, j), ring(i + 1, j + 1);
      m.F.row(f++) << ring(i, j), ring(i + 1, j + 1), ring(i, j + 1);
    }
  for (int j = 0; j < slices; ++j)
    m.F.row(f++) << ring(rings - 1, j), south, ring(rings - 1, j + 1);
  return m;
}

void BM_ObbTreeBuild_Sphere100k(benchmark::State& state) {
  const SphereMesh m = uv_sphere(1.0, 250, 201, Eigen::Vector3d::Zero());  // 100000 faces
  for (auto _ : state) {
    partsynth::ObbTree t = partsynth::ObbTree::build(m.V, m.F);
    benchmark::DoNotOptimize(t.num_nodes());
  }
  state.SetItemsProcessed(state.iterations() * m.F.rows());
  state.counters["faces"] = static_cast<double>(m.F.rows());
}
BENCHMARK(BM_ObbTreeBuild_Sphere100k)->Unit(benchmark::kMillisecond);

struct SpherePair {
  SphereMesh a, b;
  partsynth::ObbTree ta, tb;
};

const SpherePair& sphere_pair_20k() {
  static const SpherePair p = [] {
    SpherePair s;
    s.a = uv_sphere(1.0, 100, 101, Eigen::Vector3d::Zero());  // 20000 faces
    s.b = uv_sphere(1.0, 100, 101, Eigen::Vector3d(1.0, 0.3, 0.2));
    s.ta = partsynth::ObbTree::build(s.a.V, s.a.F);
    s.tb = partsynth::ObbTree::build(s.b.V, s.b.F);
    return s;
  }();
  return p;
}

void BM_TreesIntersect_Spheres20k(benchmark::State& state) {  // early exit at the first hit
  const SpherePair& p = sphere_pair_20k();
  for (auto _ : state)
    benchmark::DoNotOptimize(partsynth::trees_intersect(p.ta, p.tb, p.a.V, p.a.F, p.b.V, p.b.F));
}
BENCHMARK(BM_TreesIntersect_Spheres20k)->Unit(benchmark::kMicrosecond);

void BM_AllIntersectingPairs_Spheres20k(benchmark::State& state) {  // full traversal
  const SpherePair& p = sphere_pair_20k();
  long hits = 0;
  for (auto _ : state) {
    hits = 0;
    partsynth::for_each_intersecting_face_pair(
        p.ta, p.tb, p.a.V, p.a.F, p.b.V, p.b.F,
        [&](int, int, const partsynth::TriTriResult&) { ++hits; });
    benchmark::DoNotOptimize(hits);
  }
  state.counters["hits"] = static_cast<double>(hits);
}
BENCHMARK(BM_AllIntersectingPairs_Spheres20k)->Unit(benchmark::kMillisecond);

void BM_OverlappingLeafPairs_Spheres20k(benchmark::State& state) {  // boxes only
  const SpherePair& p = sphere_pair_20k();
  long pairs = 0;
  for (auto _ : state) {
    pairs = 0;
    partsynth::for_each_overlapping_leaf_pair(p.ta, p.tb, 0.0, [&](int, int) { ++pairs; });
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["leaf_pairs"] = static_cast<double>(pairs);
}
BENCHMARK(BM_OverlappingLeafPairs_Spheres20k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

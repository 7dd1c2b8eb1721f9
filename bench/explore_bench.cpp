// Exploration and synthesis benchmarks (thesis §4.4–4.5): multi-relation best fit over 700 and
// 100,000 shapes, one parameter edit with OBB update, one exchange of 10k-face parts.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "partsynth/explore/collection_context.h"
#include "partsynth/explore/edit_parameters.h"
#include "partsynth/explore/session.h"
#include "partsynth/param/analyze_collection.h"
#include "partsynth/sample/generate.h"
#include "partsynth/synth/exchange_part.h"

namespace {

using namespace partsynth;

std::shared_ptr<const CollectionContext> chairs(int count, int resolution = 24) {
  static std::map<std::pair<int, int>, std::shared_ptr<const CollectionContext>> cache;
  auto& c = cache[{count, resolution}];
  if (!c) {
    sample::SampleOptions o;
    o.count = count;
    o.resolution = resolution;
    Collection col = sample::generate_collection(sample::Family::chairs, o);
    CollectionAnalysis a = analyze_collection(col);
    c = std::make_shared<const CollectionContext>(
        make_collection_context(std::move(col), std::move(a)));
  }
  return c;
}

/// A session on shape 0 with the legs–seat parameters altered (the query of a real exploration).
Session edited_session(std::shared_ptr<const CollectionContext> ctx) {
  Session s(ctx);
  s.select_shape(0);
  s.select_edge("legs", "seat");
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]];
  s.set_parameters(rel.score_min + 0.7 * (rel.score_max - rel.score_min));
  return s;
}

void BM_BestFitAllRelations700(benchmark::State& state) {
  const auto ctx = chairs(700);
  Session s = edited_session(ctx);
  const std::vector<double> q = ctx->index.encode(session_tallies(s.shape(), *ctx));
  for (auto _ : state) {
    auto fits = ctx->index.nearest(q.data(), 0.2, 5, 0);
    benchmark::DoNotOptimize(fits);
  }
  state.counters["shapes"] = ctx->index.num_shapes();
  state.counters["dimension"] = ctx->index.dimension();
}
BENCHMARK(BM_BestFitAllRelations700)->Unit(benchmark::kMicrosecond);

/// Including the query encoding from the session (what Session::best_fit_shapes does).
void BM_SessionBestFit700(benchmark::State& state) {
  const auto ctx = chairs(700);
  Session s = edited_session(ctx);
  BestFitOptions o;
  o.all_relations = true;
  o.exclude_shape = 0;
  for (auto _ : state) {
    auto fits = s.best_fit_shapes(o);
    benchmark::DoNotOptimize(fits);
  }
}
BENCHMARK(BM_SessionBestFit700)->Unit(benchmark::kMicrosecond);

/// 100,000 sample-like shapes: rows resampled from the 700 real chairs' rows, with a little noise
/// on the parameters (the count terms are kept, they are discrete).
void BM_BestFitAllRelations100k(benchmark::State& state) {
  const auto ctx = chairs(700);
  const BestFitIndex& base = ctx->index;
  const int n = 100000, dim = base.dimension();
  std::vector<double> data(static_cast<size_t>(n) * dim);
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<int> pick(0, base.num_shapes() - 1);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<bool> is_count(static_cast<size_t>(dim), false);
  for (const auto& b : base.blocks()) is_count[static_cast<size_t>(b.offset + b.num_params)] = true;
  for (int i = 0; i < n; ++i) {
    const double* src = base.row(pick(rng));
    for (int j = 0; j < dim; ++j)
      data[static_cast<size_t>(i) * dim + j] =
          src[j] + (is_count[static_cast<size_t>(j)] ? 0.0 : noise(rng));
  }
  const BestFitIndex big(base.blocks(), std::move(data), ctx->analysis.relations);
  Session s = edited_session(ctx);
  const std::vector<double> q = big.encode(session_tallies(s.shape(), *ctx));
  for (auto _ : state) {
    auto fits = big.nearest(q.data(), 0.2, 5);
    benchmark::DoNotOptimize(fits);
  }
  state.counters["shapes"] = big.num_shapes();
}
BENCHMARK(BM_BestFitAllRelations100k)->Unit(benchmark::kMillisecond);

/// One slider edit on a four-legged chair: 4 propagated edges, 4 OBBs moved.
void BM_ParameterEdit(benchmark::State& state) {
  const auto ctx = chairs(60);
  Session s(ctx);
  s.select_shape(0);
  const EdgeSelection sel = s.select_edge("legs", "seat");
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[sel.edge]];
  SessionShape shape = s.shape();
  double f = 0.1;
  for (auto _ : state) {
    f = f > 0.9 ? 0.1 : f + 0.01;
    auto edit =
        set_edge_parameters(shape, *ctx, sel, rel.score_min + f * (rel.score_max - rel.score_min));
    benchmark::DoNotOptimize(edit);
  }
}
BENCHMARK(BM_ParameterEdit)->Unit(benchmark::kMicrosecond);

/// The same through the session, with its history (one state copy per edit).
void BM_SessionParameterEdit(benchmark::State& state) {
  const auto ctx = chairs(60);
  Session s(ctx, SessionOptions{64});
  s.select_shape(0);
  const EdgeSelection sel = s.select_edge("legs", "seat");
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[sel.edge]];
  double f = 0.1;
  for (auto _ : state) {
    f = f > 0.9 ? 0.1 : f + 0.01;
    auto edit = s.set_parameters(rel.score_min + f * (rel.score_max - rel.score_min));
    benchmark::DoNotOptimize(edit);
  }
}
BENCHMARK(BM_SessionParameterEdit)->Unit(benchmark::kMicrosecond);

/// Midpoint subdivision (each triangle into four), geometry unchanged.
void subdivide(Shape& s) {
  const Mesh& m = s.mesh;
  std::map<std::pair<int, int>, int> mid;
  std::vector<Eigen::Vector3d> V;
  for (int v = 0; v < m.num_vertices(); ++v) V.push_back(m.V.row(v).transpose());
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    V.push_back((V[a] + V[b]) / 2);
    return mid[key] = static_cast<int>(V.size()) - 1;
  };
  Eigen::MatrixXi F(4 * m.num_faces(), 3);
  Eigen::VectorXi L(4 * m.num_faces()), C(4 * m.num_faces());
  for (int f = 0; f < m.num_faces(); ++f) {
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    F.row(4 * f) << a, ab, ca;
    F.row(4 * f + 1) << ab, b, bc;
    F.row(4 * f + 2) << ca, bc, c;
    F.row(4 * f + 3) << ab, bc, ca;
    L.segment(4 * f, 4).setConstant(s.labels[f]);
    C.segment(4 * f, 4).setConstant(s.components[f]);
  }
  s.mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (size_t i = 0; i < V.size(); ++i)
    s.mesh.V.row(static_cast<Eigen::Index>(i)) = V[i].transpose();
  s.mesh.F = F;
  s.labels = L;
  s.components = C;
}

/// Exchange of the back between chairs whose backs have at least 10,000 faces (subdivided sample
/// chairs). quality:1 is the full exchange; quality:0 measures the surface gap of the quality
/// report in a vanishing neighbourhood, i.e. the exchange without that measurement.
void BM_Exchange10kFaceBack(benchmark::State& state) {
  static std::shared_ptr<const CollectionContext> ctx;
  static int start = -1, donor = -1;
  if (!ctx) {
    sample::SampleOptions o;
    o.count = 12;
    Collection col = sample::generate_collection(sample::Family::chairs, o);
    const int back = *col.labels.find("back");
    for (Shape& s : col.shapes)
      for (int round = 0; round < 6; ++round) {
        int faces = 0;
        for (int f = 0; f < s.num_faces(); ++f) faces += s.labels[f] == back;
        if (faces >= 10000 || faces == 0) break;
        subdivide(s);
      }
    CollectionAnalysis a = analyze_collection(col);
    ctx = std::make_shared<const CollectionContext>(
        make_collection_context(std::move(col), std::move(a)));
    for (int i = 0; i < ctx->num_shapes(); ++i) {
      int n = 0;
      for (const auto& p : ctx->analysis.graphs[i].parts)
        if (p.label == back && p.faces.size() >= 10000) ++n;
      if (n == 1 && start < 0)
        start = i;
      else if (n == 1 && donor < 0)
        donor = i;
    }
  }
  if (start < 0 || donor < 0) {
    state.SkipWithError("no two chairs with 10k-face backs");
    return;
  }
  Session s(ctx);
  s.select_shape(start);
  const EdgeSelection sel = s.select_edge("back", "seat");
  const SessionShape shape = s.shape();
  size_t faces = 0;
  for (const auto& p : ctx->analysis.graphs[donor].parts)
    if (p.label == *ctx->labels.find("back")) faces = p.faces.size();
  for (auto _ : state) {
    ExchangeOptions eo;
    eo.quality_radius = state.range(0) ? 1.5 : 1e-12;
    ExchangeResult r = exchange_part(*ctx, shape, sel, donor, eo);
    benchmark::DoNotOptimize(r);
  }
  state.counters["donor_part_faces"] = static_cast<double>(faces);
  state.counters["shape_faces"] = shape.mesh().num_faces();
}
BENCHMARK(BM_Exchange10kFaceBack)
    ->ArgName("quality")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

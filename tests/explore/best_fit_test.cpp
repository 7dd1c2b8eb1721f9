// Best fits (thesis §4.4.2, eq. 4.10–4.13) equal a brute-force search.
#include "partsynth/explore/best_fit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "explore_fixtures.h"
#include "partsynth/core/error.h"
#include "partsynth/explore/session.h"

namespace partsynth {
namespace {

/// eq. 4.11–4.13 written out directly from the relations, for every shape, sorted.
std::vector<ShapeFit> brute_force_shapes(const CollectionContext& ctx, const SessionShape& query,
                                         double omega, int exclude) {
  const auto& rels = ctx.analysis.relations;
  auto averaged = [&](const Relation& r, const std::vector<Eigen::VectorXd>& ys) {
    if (ys.empty()) return Eigen::VectorXd((r.score_max + r.score_min) / 2.0);  // midpoint
    Eigen::VectorXd m = Eigen::VectorXd::Zero(r.num_params);
    for (const auto& y : ys) m += y;
    return Eigen::VectorXd(m / double(ys.size()));
  };
  auto z = [&](const Relation& r, int count) {
    const int lo = r.edges_per_shape_min, hi = r.edges_per_shape_max;
    return hi - lo > 0 ? omega * double(count - lo) / double(hi - lo) : 0.0;
  };
  std::vector<Eigen::VectorXd> qy(rels.size());
  std::vector<double> qz(rels.size());
  for (size_t r = 0; r < rels.size(); ++r) {
    std::vector<Eigen::VectorXd> ys;
    for (int e = 0; e < query.num_edges(); ++e)
      if (query.edge_relation[e] == static_cast<int>(r)) ys.push_back(query.parameters[e]);
    qy[r] = rels[r].num_params > 0 ? averaged(rels[r], ys) : Eigen::VectorXd();
    qz[r] = z(rels[r], static_cast<int>(ys.size()));
  }
  std::vector<ShapeFit> all;
  for (int i = 0; i < ctx.num_shapes(); ++i) {
    if (i == exclude) continue;
    double total = 0;
    for (size_t r = 0; r < rels.size(); ++r) {
      std::vector<Eigen::VectorXd> ys;
      for (size_t k = 0; k < rels[r].edges.size(); ++k)
        if (rels[r].edges[k].shape == i) ys.push_back(rels[r].scores.row(k).transpose());
      const double dz = qz[r] - z(rels[r], static_cast<int>(ys.size()));
      double s = dz * dz;
      if (rels[r].num_params > 0) s += (qy[r] - averaged(rels[r], ys)).squaredNorm();
      total += std::sqrt(s);
    }
    all.push_back({i, total});
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const ShapeFit& a, const ShapeFit& b) { return a.distance < b.distance; });
  return all;
}

void expect_same(const std::vector<ShapeFit>& fast, const std::vector<ShapeFit>& brute, int k) {
  ASSERT_EQ(fast.size(), static_cast<size_t>(std::min<int>(k, static_cast<int>(brute.size()))));
  for (size_t i = 0; i < fast.size(); ++i) {
    EXPECT_NEAR(fast[i].distance, brute[i].distance, 1e-12) << "rank " << i;
    // Equal distances may swap shapes only if they really tie.
    if (fast[i].shape != brute[i].shape) {
      EXPECT_NEAR(fast[i].distance, brute[i].distance, 1e-14);
    }
  }
}

TEST(BestFit, AllRelationsEqualsBruteForce) {
  for (auto [family, count] : {std::pair{sample::Family::chairs, 60},
                               {sample::Family::vases, 60},
                               {sample::Family::candelabra, 28}}) {
    const auto ctx = testing::sample_context(family, count);
    std::mt19937 rng(7);
    for (int shape = 0; shape < ctx->num_shapes(); shape += 5) {
      Session s(ctx);
      s.select_shape(shape);
      // Alter one explorable edge at random.
      for (int e = 0; e < s.shape().num_edges(); ++e) {
        const int r = s.shape().edge_relation[e];
        if (r < 0 || ctx->analysis.relations[r].num_params == 0) continue;
        const Relation& rel = ctx->analysis.relations[r];
        s.select_edge(s.shape().graph.adjacency[e].p, s.shape().graph.adjacency[e].q);
        std::uniform_real_distribution<double> u(0, 1);
        Eigen::VectorXd y(rel.num_params);
        for (int j = 0; j < rel.num_params; ++j)
          y[j] = rel.score_min[j] + u(rng) * (rel.score_max[j] - rel.score_min[j]);
        s.set_parameters(y);
        break;
      }
      for (double omega : {0.0, 0.2, 3.0, 100.0})
        for (int exclude : {-1, shape}) {
          BestFitOptions o;
          o.all_relations = true;
          o.omega = omega;
          o.k = 7;
          o.exclude_shape = exclude;
          const auto fast = s.best_fit_shapes(o);
          const auto brute = brute_force_shapes(*ctx, s.shape(), omega, exclude);
          SCOPED_TRACE(sample::family_name(family) + " shape " + std::to_string(shape) + " omega " +
                       std::to_string(omega));
          expect_same(fast, brute, o.k);
          for (const auto& f : fast) EXPECT_NE(f.shape, exclude);
        }
    }
  }
}

TEST(BestFit, UnalteredShapeFindsItselfAtDistanceZero) {
  const auto ctx = testing::sample_context(sample::Family::vases, 60);
  Session s(ctx);
  s.select_shape(11);
  BestFitOptions o;
  o.all_relations = true;
  o.k = 1;
  const auto fit = s.best_fit_shapes(o);
  ASSERT_EQ(fit.size(), 1u);
  EXPECT_NEAR(fit[0].distance, 0.0, 1e-12);
  // Another shape with the same vector may tie; the best must have distance 0 either way.
}

TEST(BestFit, SingleRelationEqualsBruteForce) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  Session s(ctx);
  s.select_shape(4);
  s.select_edge("legs", "seat");
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]];
  for (double f : {0.0, 0.3, 0.9}) {
    s.set_parameters(rel.score_min + f * (rel.score_max - rel.score_min));
    const Eigen::VectorXd y = s.shape().parameters[s.selection()->edge];
    for (int exclude : {-1, 4}) {
      BestFitOptions o;
      o.k = 6;
      o.exclude_shape = exclude;
      const auto fast = s.best_fit_edges(o);
      std::vector<EdgeFit> brute;
      for (size_t i = 0; i < rel.edges.size(); ++i)
        if (rel.edges[i].shape != exclude)
          brute.push_back({rel.edges[i].shape, rel.edges[i].edge, static_cast<int>(i),
                           (rel.scores.row(i).transpose() - y).norm()});
      std::stable_sort(brute.begin(), brute.end(),
                       [](auto& a, auto& b) { return a.distance < b.distance; });
      ASSERT_EQ(fast.size(), 6u);
      for (size_t i = 0; i < fast.size(); ++i) {
        EXPECT_NEAR(fast[i].distance, brute[i].distance, 1e-14);
        EXPECT_EQ(fast[i].relation_edge, brute[i].relation_edge);
        EXPECT_NE(fast[i].shape, exclude);
      }
      // The shapes version lists each shape once, by its best edge.
      const auto shapes = s.best_fit_shapes(o);
      std::vector<int> seen;
      for (const auto& sf : shapes) {
        EXPECT_EQ(std::count(seen.begin(), seen.end(), sf.shape), 0);
        seen.push_back(sf.shape);
      }
      ASSERT_FALSE(shapes.empty());
      EXPECT_EQ(shapes[0].shape, fast[0].shape);
    }
  }
}

// Synthetic rows: the early-exit scan equals a plain evaluation for random blocks and queries.
TEST(BestFit, FlatScanEqualsNaiveOnRandomRows) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 1);
  std::vector<BestFitIndex::Block> blocks{{0, 0, 2}, {1, 3, 1}, {2, 5, 0}, {3, 6, 2}};
  const int dim = 9, n = 3000;
  std::vector<double> data(static_cast<size_t>(n) * dim);
  for (double& v : data) v = g(rng);
  // Duplicate some rows to create exact ties.
  for (int i = 0; i < 50; ++i)
    std::copy_n(data.begin() + i * dim, dim, data.begin() + (i + 1000) * dim);
  const BestFitIndex index(blocks, data);
  ASSERT_EQ(index.num_shapes(), n);
  ASSERT_EQ(index.dimension(), dim);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q(dim);
    for (double& v : q) v = g(rng);
    if (trial % 4 == 0) std::copy_n(data.begin() + trial * dim, dim, q.begin());
    const double omega = trial * 0.3;
    std::vector<ShapeFit> all;
    for (int i = 0; i < n; ++i) {
      double t = 0;
      for (const auto& b : blocks) {
        double s = 0;
        for (int j = 0; j < b.num_params; ++j)
          s += std::pow(q[b.offset + j] - data[i * dim + b.offset + j], 2);
        s += omega * omega *
             std::pow(q[b.offset + b.num_params] - data[i * dim + b.offset + b.num_params], 2);
        t += std::sqrt(s);
      }
      all.push_back({i, t});
    }
    std::stable_sort(all.begin(), all.end(),
                     [](auto& a, auto& b) { return a.distance < b.distance; });
    const auto fast = index.nearest(q.data(), omega, 10);
    ASSERT_EQ(fast.size(), 10u);
    for (int i = 0; i < 10; ++i) {
      EXPECT_EQ(fast[i].shape, all[i].shape) << "trial " << trial << " rank " << i;
      EXPECT_NEAR(fast[i].distance, all[i].distance, 1e-12);
    }
  }
}

TEST(BestFit, RejectsBadOptions) {
  const auto ctx = testing::sample_context(sample::Family::vases, 60);
  const std::vector<double> q(ctx->index.dimension(), 0.0);
  EXPECT_THROW(ctx->index.nearest(q.data(), -1.0, 3), UsageError);
  EXPECT_THROW(ctx->index.nearest(q.data(), 0.2, 0), UsageError);
}

}  // namespace
}  // namespace partsynth

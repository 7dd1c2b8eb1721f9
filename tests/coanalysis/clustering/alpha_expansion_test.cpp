#include "partsynth/coanalysis/refinement/alpha_expansion.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

PottsEnergy random_energy(int n, int L, std::mt19937& rng, double max_weight) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PottsEnergy e;
  e.unary = Eigen::MatrixXd(n, L);
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < L; ++l) e.unary(i, l) = 3 * u(rng);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (u(rng) < 0.5) {
        e.edges.push_back({a, b});
        e.weights.push_back(max_weight * u(rng));
      }
  return e;
}

/// Minimum over all L^n labelings.
double brute_force_minimum(const PottsEnergy& e) {
  const int n = static_cast<int>(e.unary.rows()), L = static_cast<int>(e.unary.cols());
  Eigen::VectorXi l = Eigen::VectorXi::Zero(n);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    best = std::min(best, potts_energy(e, l));
    int i = 0;
    while (i < n && ++l[i] == L) l[i++] = 0;
    if (i == n) break;
  }
  return best;
}

/// The best single expansion move from `labels` over all 2^n binary choices, for every α.
double best_expansion_move(const PottsEnergy& e, const Eigen::VectorXi& labels) {
  const int n = static_cast<int>(labels.size()), L = static_cast<int>(e.unary.cols());
  double best = potts_energy(e, labels);
  for (int alpha = 0; alpha < L; ++alpha)
    for (int mask = 0; mask < (1 << n); ++mask) {
      Eigen::VectorXi m = labels;
      for (int i = 0; i < n; ++i)
        if (mask & (1 << i)) m[i] = alpha;
      best = std::min(best, potts_energy(e, m));
    }
  return best;
}

TEST(AlphaExpansion, TwoLabelsEqualsBruteForceMinimum) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const PottsEnergy e = random_energy(8, 2, rng, 2.0);
    const Eigen::VectorXi l = alpha_expansion(e, Eigen::VectorXi::Zero(8));
    EXPECT_NEAR(potts_energy(e, l), brute_force_minimum(e), 1e-9) << "trial " << trial;
  }
}

TEST(AlphaExpansion, ThreeLabelsMatchesBruteForceOnTinyGraphs) {
  // Alpha expansion is exact per move and within 2× of the optimum overall for Potts; on these
  // tiny graphs it reaches the brute-force minimum. Every result is checked to be a local
  // minimum w.r.t. every expansion move (all 2^n moves enumerated) and within the bound.
  std::mt19937 rng(11);
  int optimal = 0;
  const int trials = 40;
  for (int trial = 0; trial < trials; ++trial) {
    const PottsEnergy e = random_energy(7, 3, rng, 1.5);
    Eigen::VectorXi init(7);
    for (int i = 0; i < 7; ++i) init[i] = static_cast<int>(rng() % 3);
    const Eigen::VectorXi l = alpha_expansion(e, init);
    const double E = potts_energy(e, l), Emin = brute_force_minimum(e);
    EXPECT_NEAR(E, best_expansion_move(e, l), 1e-9) << "trial " << trial;
    EXPECT_LE(E, 2 * Emin + 1e-9);
    if (E <= Emin + 1e-9) ++optimal;
  }
  std::printf("alpha expansion reached the brute-force minimum in %d of %d 3-label problems\n",
              optimal, trials);
  EXPECT_GE(optimal, trials * 9 / 10);
}

TEST(AlphaExpansion, ChainSmoothsANoisyLabel) {
  // 5 nodes in a chain, node 2 weakly prefers label 1, its neighbours strongly prefer 0.
  PottsEnergy e;
  e.unary = Eigen::MatrixXd(5, 2);
  e.unary << 0, 5, 0, 5, 0.3, 0, 0, 5, 0, 5;
  for (int i = 0; i < 4; ++i) e.edges.push_back({i, i + 1}), e.weights.push_back(1.0);
  const Eigen::VectorXi l = alpha_expansion(e, Eigen::VectorXi::Ones(5));
  EXPECT_EQ(l, Eigen::VectorXi::Zero(5));
  EXPECT_NEAR(potts_energy(e, l), 0.3, 1e-12);
}

TEST(AlphaExpansion, RejectsBadInput) {
  PottsEnergy e;
  e.unary = Eigen::MatrixXd::Zero(2, 2);
  e.edges = {{0, 1}};
  e.weights = {-1};
  EXPECT_THROW(alpha_expansion(e, Eigen::VectorXi::Zero(2)), PreconditionError);
  e.weights = {1};
  EXPECT_THROW(alpha_expansion(e, Eigen::VectorXi::Constant(2, 2)), PreconditionError);
  EXPECT_THROW(alpha_expansion(e, Eigen::VectorXi::Zero(3)), PreconditionError);
  e.edges = {{0, 0}};
  EXPECT_THROW(alpha_expansion(e, Eigen::VectorXi::Zero(2)), PreconditionError);
  PottsEnergy empty;
  empty.unary = Eigen::MatrixXd(0, 3);
  EXPECT_EQ(alpha_expansion(empty, Eigen::VectorXi(0)).size(), 0);
}

}  // namespace
}  // namespace partsynth

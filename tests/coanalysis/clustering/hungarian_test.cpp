#include "partsynth/coanalysis/evaluation/hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

/// Minimum total cost of assigning min(n, m) rows to distinct columns, over all permutations.
double brute_force(const Eigen::MatrixXd& c) {
  const bool t = c.rows() > c.cols();
  const Eigen::MatrixXd a = t ? Eigen::MatrixXd(c.transpose()) : c;  // rows <= cols
  std::vector<int> cols(static_cast<size_t>(a.cols()));
  std::iota(cols.begin(), cols.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double s = 0;
    for (Eigen::Index i = 0; i < a.rows(); ++i) s += a(i, cols[static_cast<size_t>(i)]);
    best = std::min(best, s);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}

TEST(Hungarian, MatchesBruteForceOverPermutations) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> val(-5, 20);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 6, m = 1 + (trial / 6) % 6;
    Eigen::MatrixXd c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = trial % 2 ? val(rng) : val(rng) * 0.37;  // ties too
    const std::vector<int> a = min_cost_assignment(c);
    ASSERT_EQ(static_cast<int>(a.size()), n);
    std::vector<char> used(static_cast<size_t>(m), 0);
    double total = 0;
    int assigned = 0;
    for (int i = 0; i < n; ++i) {
      if (a[static_cast<size_t>(i)] < 0) continue;
      ASSERT_LT(a[static_cast<size_t>(i)], m);
      EXPECT_FALSE(used[static_cast<size_t>(a[static_cast<size_t>(i)])]);
      used[static_cast<size_t>(a[static_cast<size_t>(i)])] = 1;
      total += c(i, a[static_cast<size_t>(i)]);
      ++assigned;
    }
    EXPECT_EQ(assigned, std::min(n, m));
    EXPECT_NEAR(total, brute_force(c), 1e-9) << "trial " << trial << " (" << n << "x" << m << ")";
  }
}

TEST(Hungarian, EdgeCases) {
  EXPECT_TRUE(min_cost_assignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(min_cost_assignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  Eigen::MatrixXd c(1, 1);
  c << std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(min_cost_assignment(c), PreconditionError);
}

}  // namespace
}  // namespace partsynth

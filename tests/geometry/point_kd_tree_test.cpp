#include "partsynth/geometry/point_kd_tree.h"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace partsynth {
namespace {

TEST(PointKdTree, NearestPointsMatchABruteForceSearch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd P(200, 3);
  for (Eigen::Index i = 0; i < P.rows(); ++i) P.row(i) << u(rng), u(rng), u(rng);
  const PointKdTree tree(P);
  EXPECT_EQ(tree.size(), 200);
  EXPECT_EQ(tree.points(), P);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    std::vector<std::pair<double, int>> all;
    for (int i = 0; i < 200; ++i) all.emplace_back((P.row(i).transpose() - q).squaredNorm(), i);
    std::sort(all.begin(), all.end());
    double d2 = -1;
    EXPECT_EQ(tree.nearest(q, &d2), all[0].second);
    EXPECT_DOUBLE_EQ(d2, all[0].first);
    int idx[5];
    double dist[5];
    ASSERT_EQ(tree.nearest(q, 5, idx, dist), 5);
    for (int k = 0; k < 5; ++k) {
      EXPECT_EQ(idx[k], all[static_cast<size_t>(k)].second);
      EXPECT_DOUBLE_EQ(dist[k], all[static_cast<size_t>(k)].first);
    }
  }
}

TEST(PointKdTree, FewerPointsThanAskedAndNoPoints) {
  Eigen::MatrixXd P(2, 3);
  P << 0, 0, 0, 1, 0, 0;
  const PointKdTree tree(P);
  int idx[4];
  double dist[4];
  EXPECT_EQ(tree.nearest(Eigen::Vector3d(0.9, 0, 0), 4, idx, dist), 2);
  EXPECT_EQ(idx[0], 1);
  EXPECT_EQ(idx[1], 0);
  const PointKdTree empty{Eigen::MatrixXd(0, 3)};
  double d2 = 0;
  EXPECT_EQ(empty.nearest(Eigen::Vector3d::Zero(), &d2), -1);
  EXPECT_EQ(empty.nearest(Eigen::Vector3d::Zero(), 3, idx, dist), 0);
}

}  // namespace
}  // namespace partsynth

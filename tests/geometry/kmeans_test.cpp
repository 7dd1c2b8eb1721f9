#include "partsynth/geometry/kmeans.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

TEST(KMeans, SeparatesThreeBlobsExactly) {
  // Three tight blobs of four points each, far apart: any correct k-means finds them.
  Eigen::MatrixXd X(12, 2);
  const double cx[3] = {0, 10, 0}, cy[3] = {0, 0, 10};
  for (int b = 0; b < 3; ++b)
    for (int j = 0; j < 4; ++j) X.row(4 * b + j) << cx[b] + 0.1 * (j % 2), cy[b] + 0.1 * (j / 2);
  const KMeansResult r = kmeans(X, 3);
  ASSERT_EQ(r.assignment.size(), 12);
  for (int b = 0; b < 3; ++b)
    for (int j = 1; j < 4; ++j) EXPECT_EQ(r.assignment[4 * b + j], r.assignment[4 * b]);
  EXPECT_NE(r.assignment[0], r.assignment[4]);
  EXPECT_NE(r.assignment[0], r.assignment[8]);
  EXPECT_NE(r.assignment[4], r.assignment[8]);
  // Inertia: each blob's points are 0.05 from its center in x and y: 4 · 2 · 0.05² per blob.
  EXPECT_NEAR(r.inertia, 3 * 4 * 2 * 0.0025, 1e-12);
  EXPECT_NEAR(r.centers.row(r.assignment[4]).x(), 10.05, 1e-12);
}

TEST(KMeans, KIsCappedByDistinctPoints) {
  Eigen::MatrixXd X(5, 1);
  X << 1, 1, 2, 2, 2;
  const KMeansResult r = kmeans(X, 4);
  EXPECT_EQ(r.centers.rows(), 2);
  EXPECT_EQ(r.assignment[0], r.assignment[1]);
  EXPECT_NE(r.assignment[0], r.assignment[2]);
  EXPECT_DOUBLE_EQ(r.inertia, 0.0);
}

TEST(KMeans, DeterministicForASeed) {
  Eigen::MatrixXd X = Eigen::MatrixXd::Random(200, 3);
  EXPECT_EQ(kmeans(X, 5).assignment, kmeans(X, 5).assignment);
}

TEST(KMeans, RejectsEmptyInputAndBadK) {
  EXPECT_THROW(kmeans(Eigen::MatrixXd(0, 2), 2), PreconditionError);
  EXPECT_THROW(kmeans(Eigen::MatrixXd::Zero(3, 2), 0), PreconditionError);
}

}  // namespace
}  // namespace partsynth

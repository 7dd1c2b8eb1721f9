// Segment clustering on landmark shapes (landmark_segments.h): the landmark choice, the vote of
// the nearest landmarks, and a whole clustering through landmarks.
#include <gtest/gtest.h>

#include <cmath>

#include "partsynth/coanalysis/clustering/histogram_clustering.h"
#include "partsynth/coanalysis/clustering/landmark_segments.h"
#include "partsynth/core/error.h"
#include "synthetic_collection.h"

namespace partsynth {
namespace {

TEST(LandmarkShapes, EvenlyAcrossTheCollection) {
  EXPECT_EQ(landmark_shapes(10, 4), (std::vector<int>{0, 2, 5, 7}));
  EXPECT_EQ(landmark_shapes(3, 5), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(landmark_shapes(3, 0), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(landmark_shapes(6, 6), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_TRUE(landmark_shapes(0, 4).empty());
}

// Points on a line; distance |x_i − x_j|. Landmarks 0, 1 (label 0), 10, 11 (label 1) and a
// landmark at 2 labeled 1 against its neighbours: it keeps its own label.
TEST(VoteFromLandmarks, NearestLandmarksDecideAndLandmarksKeepTheirLabel) {
  const std::vector<double> x{0, 1, 10, 11, 2, 0.5, 10.4, 6.5, 5.5};
  Eigen::MatrixXd E(static_cast<Eigen::Index>(x.size()), 1);
  for (size_t i = 0; i < x.size(); ++i) E(static_cast<Eigen::Index>(i), 0) = x[i];
  const NodeDistance d = [&](int i, int j) {
    return std::abs(x[static_cast<size_t>(i)] - x[static_cast<size_t>(j)]);
  };
  const std::vector<int> landmarks{0, 1, 2, 3, 4};
  Eigen::VectorXi labels(5);
  labels << 0, 0, 1, 1, 1;
  const Eigen::VectorXi out = vote_from_landmarks(E, d, landmarks, labels, 2);
  ASSERT_EQ(out.size(), 9);
  EXPECT_EQ(out.head(5), labels);
  // 0.5: nearest 0 and 1 (both label 0).
  EXPECT_EQ(out[5], 0);
  // 10.4: nearest 10 and 11.
  EXPECT_EQ(out[6], 1);
  // 6.5: nearest 2 (d 4.5, label 1) and 10 (d 3.5, label 1).
  EXPECT_EQ(out[7], 1);
  // 5.5 with 3 voters: 2 (3.5, label 1), 1 (4.5, label 0), 10 (4.5, label 1): weights
  // exp(−(3.5/4.5)²) + e^{−1} for label 1 against e^{−1} for label 0.
  EXPECT_EQ(vote_from_landmarks(E, d, landmarks, labels, 3)[8], 1);
  // One voter: the single nearest landmark decides.
  EXPECT_EQ(vote_from_landmarks(E, d, landmarks, labels, 1)[8], 1);
  // 0.5 with the landmark at 0 relabeled 1 and two voters: 0 and 1 are both 0.5 away, equal
  // weights e^{−1} for labels 1 and 0 — a tie, which goes to the smaller label.
  Eigen::VectorXi tie = labels;
  tie[0] = 1;
  EXPECT_EQ(vote_from_landmarks(E, d, landmarks, tie, 2)[5], 0);
  EXPECT_THROW(vote_from_landmarks(E, d, {}, Eigen::VectorXi(0), 2), PreconditionError);
  EXPECT_THROW(vote_from_landmarks(E, d, landmarks, labels.head(3), 2), PreconditionError);
  EXPECT_THROW(vote_from_landmarks(E, d, landmarks, labels, 0), PreconditionError);
}

// 40 synthetic shapes clustered on 8 landmark shapes label every shape's two halves as the
// clustering of the whole collection does.
TEST(HistogramClustering, LandmarkShapesLabelTheWholeCollection) {
  const auto c = testing::synthetic_collection(40);
  ClusteringInput in{&c.shapes, &c.features, &c.segments, 2, {}, false};
  HistogramClusteringOptions whole, landmarks;
  landmarks.landmarks.max_shapes = 8;
  const auto a = make_histogram_clustering(whole)->cluster(in);
  const auto b = make_histogram_clustering(landmarks)->cluster(in);
  ASSERT_EQ(a.size(), b.size());
  int left = -1, right = -1;
  for (size_t s = 0; s < b.size(); ++s)
    for (size_t f = 0; f < b[s].size(); ++f) {
      int& expected = c.truth[s][f] == 0 ? left : right;
      if (expected < 0) expected = b[s][f];
      EXPECT_EQ(b[s][f], expected) << "shape " << s << " face " << f;
      EXPECT_EQ(a[s][f] == a[0][0], b[s][f] == b[0][0]) << "shape " << s << " face " << f;
    }
  EXPECT_NE(left, right);
  // More clusters than the landmark shapes have segments: a usage error naming them.
  in.n_clusters = 33;
  landmarks.landmarks.max_shapes = 8;  // 32 landmark segments
  EXPECT_THROW(make_histogram_clustering(landmarks)->cluster(in), UsageError);
}

}  // namespace
}  // namespace partsynth

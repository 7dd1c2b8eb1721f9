// Segment clustering on landmark shapes (landmark_segments.h): the landmark choice and its
// subsets, the vote of the nearest landmarks, the agreement between labelings
// (labeling_agreement.h), and a whole clustering through landmarks.
#include <gtest/gtest.h>

#include <cmath>

#include "partsynth/coanalysis/clustering/histogram_clustering.h"
#include "partsynth/coanalysis/clustering/labeling_agreement.h"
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

// Subset t of 2 starts half a stride later: floor((2j + t) · 20 / 8). Subset 0 is the single
// subset's choice; the subsets are disjoint.
TEST(LandmarkShapes, SubsetsAreDisjointAndTheFirstIsTheDefault) {
  EXPECT_EQ(landmark_shapes(20, 4, 0, 2), (std::vector<int>{0, 5, 10, 15}));
  EXPECT_EQ(landmark_shapes(20, 4, 0, 2), landmark_shapes(20, 4));
  EXPECT_EQ(landmark_shapes(20, 4, 1, 2), (std::vector<int>{2, 7, 12, 17}));
  EXPECT_EQ(landmark_shapes(30, 10, 2, 3), (std::vector<int>{2, 5, 8, 11, 14, 17, 20, 23, 26, 29}));
  EXPECT_EQ(landmark_shapes(3, 5, 1, 3), (std::vector<int>{0, 1, 2}));  // small: every shape
  EXPECT_THROW(landmark_shapes(20, 4, 2, 2), PreconditionError);
  EXPECT_THROW(landmark_shapes(20, 4, -1, 2), PreconditionError);
  EXPECT_THROW(landmark_shapes(20, 4, 0, 0), PreconditionError);
}

// Agreement under the best renaming: {0,0,1,1} against {0,1,1,1} matches 0→0 and 1→1.
TEST(LabelingAgreement, BestOneToOneMatchingOfTheLabels) {
  Eigen::VectorXi a(4), b(4), swapped(4);
  a << 0, 0, 1, 1;
  b << 0, 1, 1, 1;
  swapped << 1, 1, 0, 0;
  EXPECT_DOUBLE_EQ(labeling_agreement(a, swapped, Eigen::VectorXd::Ones(4)), 1.0);
  EXPECT_DOUBLE_EQ(labeling_agreement(a, b, Eigen::VectorXd::Ones(4)), 0.75);
  // Weights 1, 2, 1, 1: overlap(0,0) = 1, (0,1) = 2, (1,1) = 2; 0→0, 1→1 gives 3 of 5, the
  // other matching 0→1, 1→0 only 2.
  Eigen::VectorXd w(4);
  w << 1, 2, 1, 1;
  EXPECT_DOUBLE_EQ(labeling_agreement(a, b, w), 0.6);
  // Three labels against two: the third label's nodes cannot agree.
  Eigen::VectorXi three(4);
  three << 0, 1, 2, 2;
  EXPECT_DOUBLE_EQ(labeling_agreement(three, a, Eigen::VectorXd::Ones(4)), 0.75);
  EXPECT_THROW(labeling_agreement(a, b.head(3), Eigen::VectorXd::Ones(4)), PreconditionError);
  EXPECT_THROW(labeling_agreement(a, b, Eigen::VectorXd::Zero(4)), PreconditionError);
  EXPECT_THROW(labeling_agreement(a, -b, Eigen::VectorXd::Ones(4)), PreconditionError);
}

// Of three labelings two are the same up to renaming; the odd one is not chosen although it
// comes first, and a tie goes to the smaller index.
TEST(LabelingAgreement, TheLabelingTheOthersAgreeWithIsChosen) {
  Eigen::VectorXi odd(6), one(6), renamed(6);
  odd << 0, 1, 0, 1, 0, 1;
  one << 0, 0, 1, 1, 2, 2;
  renamed << 2, 2, 0, 0, 1, 1;
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(6);
  EXPECT_EQ(most_agreeing_labeling({odd, one, renamed}, w), 1);
  EXPECT_EQ(most_agreeing_labeling({one, odd, renamed}, w), 0);
  EXPECT_EQ(most_agreeing_labeling({odd}, w), 0);
  EXPECT_THROW(most_agreeing_labeling({}, w), PreconditionError);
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
  // Three disjoint landmark subsets of 8 shapes each: the same two halves.
  HistogramClusteringOptions subsets = landmarks;
  subsets.landmarks.subsets = 3;
  const auto s3 = make_histogram_clustering(subsets)->cluster(in);
  ASSERT_EQ(s3.size(), b.size());
  for (size_t s = 0; s < s3.size(); ++s)
    for (size_t f = 0; f < s3[s].size(); ++f)
      EXPECT_EQ(s3[s][f] == s3[0][0], c.truth[s][f] == c.truth[0][0])
          << "shape " << s << " face " << f;
  subsets.landmarks.subsets = 0;
  EXPECT_THROW(make_histogram_clustering(subsets), PreconditionError);
  // More clusters than the landmark shapes have segments: a usage error naming them.
  in.n_clusters = 33;
  landmarks.landmarks.max_shapes = 8;  // 32 landmark segments
  EXPECT_THROW(make_histogram_clustering(landmarks)->cluster(in), UsageError);
}

}  // namespace
}  // namespace partsynth

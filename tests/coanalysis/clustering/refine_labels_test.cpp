#include "partsynth/coanalysis/refinement/refine_labels.h"

#include <gtest/gtest.h>

#include <random>

#include "partsynth/coanalysis/refinement/face_smoothness.h"
#include "partsynth/core/error.h"
#include "synthetic_collection.h"

namespace partsynth {
namespace {

TEST(FaceSmoothness, FlatEdgesCostMoreThanConcaveCreases) {
  DualGraph g;
  g.num_faces = 3;
  g.edges = {{0, 1, 0, 1, 1.0, 0.0, false}, {1, 2, 1, 2, 1.0, 1.5, true}, {1, 2, 2, 3, 1.0, 1.5, false}};
  SmoothnessOptions unit;  // λ = 1: the weights are the bare −log terms
  unit.smoothness = 1;
  const FaceSmoothness s = face_smoothness(g, unit);
  ASSERT_EQ(s.edges.size(), 2u);  // the two (1, 2) edges are merged
  EXPECT_NEAR(s.weights[0], -std::log(0.005), 1e-12);
  const double concave = -std::log(1.5 / std::numbers::pi);
  const double convex = -std::log(0.2 * 1.5 / std::numbers::pi);
  EXPECT_NEAR(s.weights[1], concave + convex, 1e-12);
  EXPECT_GT(s.weights[0], s.weights[1] / 2);
  SmoothnessOptions bad;
  bad.smoothness = -1;
  EXPECT_THROW(face_smoothness(g, bad), UsageError);
}

TEST(RefineLabels, RepairsNoisyInitialLabels) {
  auto c = testing::synthetic_collection(4, 12, 8);
  std::mt19937 rng(5);
  auto noisy = c.truth;
  int flipped = 0;
  for (auto& l : noisy)
    for (int& v : l)
      if (rng() % 5 == 0) v = 1 - v, ++flipped;
  ASSERT_GT(flipped, 50);
  RefinementOptions o;
  o.smoothness.smoothness = 0.5;
  const auto refined = refine_labels(c.shapes, c.features, noisy, 2, o);
  int wrong = 0, total = 0;
  for (size_t s = 0; s < refined.size(); ++s)
    for (size_t f = 0; f < refined[s].size(); ++f) wrong += refined[s][f] != c.truth[s][f], ++total;
  EXPECT_LE(wrong, total / 100) << wrong << " of " << total << " faces wrong after refinement";
}

TEST(RefineLabels, RobustInputs) {
  auto c = testing::synthetic_collection(2);
  // A one-face shape (no adjacency) is labeled by the data term alone.
  c.shapes.push_back(testing::grid_shape("one", 1, 1));
  c.shapes.back().mesh.F.conservativeResize(1, 3);
  FaceFeatures one = c.features[0];
  one.values = c.features[0].values.topRows(1);
  c.features.push_back(one);
  c.truth.push_back({0});
  const auto r = refine_labels(c.shapes, c.features, c.truth, 2);
  ASSERT_EQ(r.back().size(), 1u);
  EXPECT_EQ(r.back()[0], 0);
  // A label that no face carries (3 labels, only 0 and 1 used) is allowed.
  EXPECT_NO_THROW(refine_labels(c.shapes, c.features, c.truth, 3));
  auto bad = c.truth;
  bad[0][0] = 5;
  EXPECT_THROW(refine_labels(c.shapes, c.features, bad, 2), UsageError);
  bad = c.truth;
  bad[0].pop_back();
  EXPECT_THROW(refine_labels(c.shapes, c.features, bad, 2), UsageError);
  std::vector<FaceFeatures> none(c.shapes.size());
  EXPECT_THROW(refine_labels(c.shapes, none, c.truth, 2), UsageError);
}

}  // namespace
}  // namespace partsynth

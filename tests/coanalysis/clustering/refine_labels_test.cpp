#include "partsynth/coanalysis/refinement/refine_labels.h"

#include <gtest/gtest.h>

#include <random>

#include "partsynth/coanalysis/refinement/face_smoothness.h"
#include "partsynth/coanalysis/refinement/label_feature_model.h"
#include "partsynth/core/error.h"
#include "synthetic_collection.h"

namespace partsynth {
namespace {

TEST(FaceSmoothness, FlatEdgesCostMoreThanConcaveCreases) {
  DualGraph g;
  g.num_faces = 3;
  g.edges = {
      {0, 1, 0, 1, 1.0, 0.0, false}, {1, 2, 1, 2, 1.0, 1.5, true}, {1, 2, 2, 3, 1.0, 1.5, false}};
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

/// One shape, two labels: label 0 on continuous values 0.00..0.20, label 1 on 0.80..1.00 (21
/// faces each), and a categorical column with label 0 in category 0, label 1 in category 2.
struct TwoLabelModelInput {
  std::vector<FaceFeatures> features{1};
  std::vector<Eigen::VectorXd> areas;
  std::vector<std::vector<int>> labels{1};
  TwoLabelModelInput() {
    FaceFeatures& f = features[0];
    f.names = {"sdf", "sc"};
    f.categories = {0, 3};
    f.values.resize(42, 2);
    for (int i = 0; i <= 20; ++i) {
      f.values.row(i) << 0.01 * i, 0;
      f.values.row(21 + i) << 0.8 + 0.01 * i, 2;
      labels[0].push_back(0);
    }
    labels[0].resize(42, 1);
    areas.push_back(Eigen::VectorXd::Ones(42));
  }
  /// Cost of label 1 minus cost of label 0 for a face with these values.
  double cost_gap(const LabelFeatureModel& m, double v, int category) const {
    FaceFeatures q = features[0];
    q.values.resize(1, 2);
    q.values << v, category;
    const Eigen::MatrixXd c = label_costs(m, q);
    return c(0, 1) - c(0, 0);
  }
};

TEST(LabelFeatureModel, KernelSmoothingGivesValuesBetweenThePartsTheNearerLabel) {
  const TwoLabelModelInput in;
  LabelModelOptions raw;
  raw.kernel_bins = 0;
  const LabelFeatureModel m0 = fit_label_model(in.features, in.areas, in.labels, 2, raw);
  // Raw histograms: 0.35 and 0.65 fall in bins neither label has — both at the floor, a tie
  // (category 1: neither label has it either).
  EXPECT_NEAR(in.cost_gap(m0, 0.35, 1), 0.0, 1e-12);
  EXPECT_NEAR(in.cost_gap(m0, 0.65, 1), 0.0, 1e-12);
  const LabelFeatureModel m3 = fit_label_model(in.features, in.areas, in.labels, 2, {});
  EXPECT_EQ(LabelModelOptions{}.kernel_bins, 2.0);
  // Smoothed (σ = 2 of 24 bins): 0.3 is nearer label 0's values, 0.7 label 1's (the kernel's
  // tail over the pseudo-count floor), and a value inside a label's range is that label's by
  // far more; at 0.35 / 0.65 the raw model's tie stays a tie no more.
  const double near0 = in.cost_gap(m3, 0.3, 1), near1 = in.cost_gap(m3, 0.7, 1);
  EXPECT_GT(near0, 0.2);
  EXPECT_LT(near1, -0.2);
  EXPECT_GT(in.cost_gap(m3, 0.35, 1), 0.05);
  EXPECT_LT(in.cost_gap(m3, 0.65, 1), -0.05);
  EXPECT_GT(in.cost_gap(m3, 0.1, 1), 2 * near0);
  // Each label's distribution still sums to 1 in every column.
  for (int c = 0; c < 2; ++c)
    for (int l = 0; l < 2; ++l)
      EXPECT_NEAR(m3.log_p[static_cast<size_t>(c)].row(l).array().exp().sum(), 1.0, 1e-12);
  // The categorical column is not smoothed: category 1 keeps the floor c / (1 + 3c) for both.
  const double floor = 0.05 / (1 + 3 * 0.05);
  EXPECT_NEAR(std::exp(m3.log_p[1](0, 1)), floor, 1e-12);
  EXPECT_NEAR(std::exp(m3.log_p[1](1, 1)), floor, 1e-12);
  LabelModelOptions bad;
  bad.kernel_bins = -1;
  EXPECT_THROW(fit_label_model(in.features, in.areas, in.labels, 2, bad), PreconditionError);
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

TEST(RefineLabels, NeverTakesALabelOffTheWholeCollection) {
  // Label 2 on a sprinkle of faces whose features are those of labels 0 and 1: its model says
  // nothing, its prior is tiny and the smoothness term removes it everywhere — a round that
  // does so is undone, so the output keeps it (here: the initial labels, the first round being
  // the one that would remove it).
  auto c = testing::synthetic_collection(4, 12, 8);
  auto initial = c.truth;
  int sprinkled = 0;
  for (auto& l : initial)
    for (size_t f = 0; f < l.size(); f += 37) l[f] = 2, ++sprinkled;
  ASSERT_GT(sprinkled, 4);
  RefinementOptions o;
  o.smoothness.smoothness = 0.5;
  const auto refined = refine_labels(c.shapes, c.features, initial, 3, o);
  int with2 = 0;
  for (const auto& l : refined)
    for (int v : l) with2 += v == 2;
  EXPECT_GT(with2, 0);
  EXPECT_EQ(refined, initial);
  // Without the sprinkle the same options do change labels (the guard is not what holds them).
  auto noisy = c.truth;
  noisy[0][0] = 1 - noisy[0][0];
  EXPECT_NE(refine_labels(c.shapes, c.features, noisy, 2, o), noisy);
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
  EXPECT_THROW(refine_labels(c.shapes, c.features, bad, 2), PreconditionError);
  bad = c.truth;
  bad[0].pop_back();
  EXPECT_THROW(refine_labels(c.shapes, c.features, bad, 2), PreconditionError);
  std::vector<FaceFeatures> none(c.shapes.size());
  EXPECT_THROW(refine_labels(c.shapes, none, c.truth, 2), PreconditionError);
}

}  // namespace
}  // namespace partsynth

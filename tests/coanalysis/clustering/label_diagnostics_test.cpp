#include "partsynth/coanalysis/evaluation/label_diagnostics.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"
#include "synthetic_collection.h"

namespace partsynth {
namespace {

/// Labels per face of n 4×2 grids (16 faces of area 0.5): `left` on x < 2, `right` on x >= 2.
std::vector<std::vector<int>> halves(const std::vector<Shape>& shapes, int left, int right) {
  std::vector<std::vector<int>> l;
  for (const Shape& s : shapes) {
    l.emplace_back();
    for (int f = 0; f < s.num_faces(); ++f)
      l.back().push_back(testing::grid_half(f, 4) == 0 ? left : right);
  }
  return l;
}

TEST(LabelDiagnostics, SharesOfShapesAndArea) {
  std::vector<Shape> shapes;
  for (int i = 0; i < 6; ++i) shapes.push_back(testing::grid_shape("g" + std::to_string(i), 4, 2));
  auto labels = halves(shapes, 0, 1);
  const LabelDiagnostics ok = diagnose_labels(shapes, labels, {"a", "b"});
  ASSERT_EQ(ok.labels.size(), 2u);
  EXPECT_EQ(ok.labels[0].shapes, 6);
  EXPECT_DOUBLE_EQ(ok.labels[0].shape_share, 1.0);
  EXPECT_DOUBLE_EQ(ok.labels[0].area_share, 0.5);
  EXPECT_FALSE(ok.degenerate());
  // One shape entirely "a", and a third label on one face of one shape.
  for (int& l : labels[2]) l = 0;
  labels[3][0] = 2;
  const LabelDiagnostics bad = diagnose_labels(shapes, labels, {"a", "b", "c"});
  EXPECT_EQ(bad.single_label_shapes, 1);
  EXPECT_EQ(bad.single_label_examples, (std::vector<std::string>{"g2"}));
  EXPECT_EQ(bad.labels[2].shapes, 1);  // 1 face of 16 = 6.25 % of g3 >= 1 %: present
  EXPECT_NEAR(bad.labels[2].area_share, 1.0 / 96, 1e-12);
  EXPECT_NEAR(bad.labels[0].area_share, (48.0 + 8 - 1) / 96, 1e-12);
  ASSERT_EQ(bad.warnings.size(), 2u);  // "c" in one shape; g2 with a single label
  EXPECT_NE(bad.warnings[0].find("present in only 1 of 6"), std::string::npos);
  EXPECT_NE(bad.warnings[1].find("g2"), std::string::npos);
  // One label over most of the area.
  for (int s = 0; s < 6; ++s)
    for (int& l : labels[static_cast<size_t>(s)]) l = s == 0 ? l : 0;
  const LabelDiagnostics one = diagnose_labels(shapes, labels, {"a", "b", "c"});
  EXPECT_TRUE(one.degenerate());
  EXPECT_NE(one.warnings[0].find("label a covers"), std::string::npos);
  EXPECT_THROW(diagnose_labels(shapes, labels, {"a"}), PreconditionError);
  labels.pop_back();
  EXPECT_THROW(diagnose_labels(shapes, labels, {"a", "b", "c"}), PreconditionError);
}

TEST(LabelDiagnostics, BecameDegenerate) {
  LabelDiagnostics before, after;
  EXPECT_FALSE(became_degenerate(before, after, 100));
  after.dominant_labels = 1;
  EXPECT_TRUE(became_degenerate(before, after, 100));
  after.dominant_labels = 0;
  after.rare_labels = 1;
  EXPECT_TRUE(became_degenerate(before, after, 100));
  before.rare_labels = 1;
  EXPECT_FALSE(became_degenerate(before, after, 100));
  after.single_label_shapes = 5;  // 5 % of 100: tolerated
  EXPECT_FALSE(became_degenerate(before, after, 100));
  after.single_label_shapes = 6;
  EXPECT_TRUE(became_degenerate(before, after, 100));
}

}  // namespace
}  // namespace partsynth

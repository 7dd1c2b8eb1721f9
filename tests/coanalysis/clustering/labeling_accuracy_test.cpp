#include "partsynth/coanalysis/evaluation/labeling_accuracy.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

TEST(LabelingAccuracy, RenamedLabelsArePerfect) {
  const std::vector<Eigen::VectorXd> areas{Eigen::VectorXd::Ones(4), Eigen::VectorXd::Ones(3)};
  const std::vector<std::vector<int>> truth{{0, 0, 1, 2}, {2, 1, 1}};
  const std::vector<std::vector<int>> pred{{2, 2, 0, 1}, {1, 0, 0}};
  const LabelingAccuracy r = labeling_accuracy(areas, pred, truth);
  EXPECT_DOUBLE_EQ(r.overall, 1.0);
  EXPECT_EQ(r.matching, (std::vector<int>{1, 2, 0}));
}

TEST(LabelingAccuracy, AreaWeightedAndMatchedOncePerCollection) {
  // Shape 0: faces of area 3 and 1; the area-3 face is right -> 0.75.
  // Shape 1 uses the opposite naming: with one collection-wide matching it scores 0.
  const std::vector<Eigen::VectorXd> areas{(Eigen::VectorXd(2) << 3, 1).finished(),
                                           (Eigen::VectorXd(2) << 1, 1).finished()};
  const std::vector<std::vector<int>> truth{{0, 1}, {0, 1}};
  const std::vector<std::vector<int>> pred{{0, 0}, {1, 0}};
  const LabelingAccuracy r = labeling_accuracy(areas, pred, truth);
  // Matching 0->0, 1->1: shape 0 scores 0.75, shape 1 scores 0 -> mean 0.375;
  // matching 0->1, 1->0: shape 0 scores 0.25, shape 1 scores 1 -> mean 0.625 (the best).
  EXPECT_NEAR(r.overall, 0.625, 1e-12);
  EXPECT_NEAR(r.per_shape[0], 0.25, 1e-12);
  EXPECT_NEAR(r.per_shape[1], 1.0, 1e-12);
}

TEST(LabelingAccuracy, UnlabeledExtraClustersAndErrors) {
  const std::vector<Eigen::VectorXd> areas{Eigen::VectorXd::Ones(4)};
  // Truth -1 is skipped (face 3), predicted -1 is wrong (face 1), predicted label 1 (only on
  // the skipped face) stays unmatched: 0->0 and 2->1 are right -> 2 of 3.
  const LabelingAccuracy r = labeling_accuracy(areas, {{0, -1, 2, 1}}, {{0, 1, 1, -1}});
  EXPECT_NEAR(r.overall, 2.0 / 3.0, 1e-12);
  EXPECT_THROW(labeling_accuracy(areas, {{0, 0}}, {{0, 0, 0, 0}}), PreconditionError);
  EXPECT_THROW(labeling_accuracy(areas, {{0, 0, 0, -2}}, {{0, 0, 0, 0}}), PreconditionError);
  // Nothing to evaluate: the shape scores 1, no NaN.
  const LabelingAccuracy e = labeling_accuracy(areas, {{0, 0, 0, 0}}, {{-1, -1, -1, -1}});
  EXPECT_EQ(e.overall, 1.0);
}

}  // namespace
}  // namespace partsynth

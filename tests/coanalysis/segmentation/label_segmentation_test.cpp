// The "labels" segmentation keeps the imported label identity, so "labels" + "passthrough"
// clustering (thesis §4.2.2 "import segmentation" + §4.2.3 "pass-through") gives back a correct
// labeling unchanged.
#include "partsynth/coanalysis/segmentation/label_segmentation.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/coanalysis/evaluation/labeling_accuracy.h"
#include "partsynth/geometry/mesh_measures.h"
#include "partsynth/sample/generate.h"

namespace partsynth {
namespace {

/// The labels of a shape in the order their first faces come.
std::vector<int> first_appearance(const Shape& s) {
  std::vector<int> order;
  for (Eigen::Index f = 0; f < s.labels.size(); ++f)
    if (std::find(order.begin(), order.end(), s.labels[f]) == order.end())
      order.push_back(s.labels[f]);
  return order;
}

TEST(LabelSegmentation, IdsAreTheLabelsPlusOneInEveryShape) {
  const Collection c = sample::generate_collection(sample::Family::chairs, {.count = 6, .seed = 3});
  const auto algo = make_label_segmentation();
  for (const Shape& s : c.shapes) {
    const std::vector<int> seg = algo->segment(s, 1);
    ASSERT_EQ(static_cast<int>(seg.size()), s.num_faces());
    for (int f = 0; f < s.num_faces(); ++f)
      ASSERT_EQ(seg[static_cast<size_t>(f)], s.labels[f] + 1) << s.name << " face " << f;
  }
  // Unlabeled faces form segment 0.
  Shape partly = c.shapes[0];
  partly.labels.head(5).setConstant(-1);
  const std::vector<int> seg = algo->segment(partly, 1);
  EXPECT_EQ(seg[0], 0);
  EXPECT_EQ(seg[5], label_segment_id(partly.labels[5]));
  EXPECT_EQ(label_segment_id(-1), 0);
  EXPECT_EQ(label_segment_id(3), 4);
}

TEST(LabelSegmentation, PassthroughKeepsACorrectLabelingAtFullAccuracy) {
  // Chairs with and without backs and arms: their labels come in different first-face orders,
  // which a per-shape renumbering by first appearance turns into inconsistent labels.
  const Collection c = sample::generate_collection(sample::Family::chairs, {.count = 8, .seed = 1});
  std::set<std::vector<int>> orders;
  for (const Shape& s : c.shapes) orders.insert(first_appearance(s));
  ASSERT_GE(orders.size(), 2u) << "the sample must mix label orders for this test to mean anything";

  CoanalysisOptions opt;
  opt.segmentation = "labels";
  opt.clustering = "passthrough";
  const CoanalysisResult r = coanalyze_shapes(c.shapes, {}, opt);
  std::vector<Eigen::VectorXd> areas;
  std::vector<std::vector<int>> truth;
  for (const Shape& s : c.shapes) {
    areas.push_back(face_areas(s.mesh.V, s.mesh.F));
    truth.emplace_back(s.labels.data(), s.labels.data() + s.labels.size());
  }
  const LabelingAccuracy acc = labeling_accuracy(areas, r.labels, truth);
  EXPECT_NEAR(acc.overall, 1.0, 1e-9);
  for (size_t i = 0; i < acc.per_shape.size(); ++i)
    EXPECT_NEAR(acc.per_shape[i], 1.0, 1e-9) << c.shapes[i].name;
  std::set<int> used;
  for (const Shape& s : c.shapes)
    for (Eigen::Index f = 0; f < s.labels.size(); ++f) used.insert(s.labels[f]);
  EXPECT_EQ(r.num_labels, static_cast<int>(used.size()));
}

}  // namespace
}  // namespace partsynth

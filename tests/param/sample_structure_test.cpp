// The relations found on the sample families and the real chairs have the designed structure
// (thesis Tables B.2/B.3, THESIS-NOTES 9).
#include <gtest/gtest.h>

#include "partsynth/graph/build_shape_graph.h"
#include "partsynth/param/collection_analysis.h"
#include "partsynth/sample/generate.h"
#include "real_data.h"

using namespace partsynth;

namespace {

CollectionAnalysis analyze(const Collection& c) {
  CollectionAnalysis a;
  for (const Shape& s : c.shapes) {
    a.shape_names.push_back(s.name);
    a.graphs.push_back(build_shape_graph(s));
    a.features.push_back(edge_features(a.graphs.back()));
  }
  a.relations = fit_relations(a.graphs, a.features);
  return a;
}

const Relation& relation(const CollectionAnalysis& a, const LabelSet& labels, const char* x,
                         const char* y) {
  const int r = a.find_relation(*labels.find(x), *labels.find(y));
  if (r < 0) throw std::runtime_error(std::string("no relation ") + x + "-" + y);
  return a.relations[r];
}

}  // namespace

TEST(SampleStructure, ChairLegSeatDistanceAndScaleLoadOnTheFirstComponent) {
  sample::SampleOptions opt;
  opt.count = 120;
  Collection c = sample::generate_collection(sample::Family::chairs, opt);
  const CollectionAnalysis a = analyze(c);
  const Relation& r = relation(a, c.labels, "seat", "legs");
  EXPECT_GT(r.edges.size(), 300u);
  ASSERT_TRUE(r.kept[k_horizontal]);
  ASSERT_TRUE(r.kept[k_scale]);
  ASSERT_GE(r.num_params, 1);
  // Both load strongly on PC1: |v_j| of the standardized eigenvector above 0.5 each.
  EXPECT_GT(std::abs(r.pc_directions(k_horizontal, 0)), 0.5);
  EXPECT_GT(std::abs(r.pc_directions(k_scale, 0)), 0.5);
  // And they are strongly correlated.
  const double corr = r.covariance(k_horizontal, k_scale) /
                      std::sqrt(r.variance[k_horizontal] * r.variance[k_scale]);
  EXPECT_GT(std::abs(corr), 0.7);
  // Four legs per four-legged chair count separately (THESIS-NOTES 2).
  EXPECT_GE(r.edges_per_shape_max, 4);
  EXPECT_EQ(r.edges_per_shape_min, 1);
}

TEST(SampleStructure, VaseNeckAndBaseDropHorizontalDistanceAndAngle) {
  sample::SampleOptions opt;
  opt.count = 100;
  Collection c = sample::generate_collection(sample::Family::vases, opt);
  const CollectionAnalysis a = analyze(c);
  for (const char* part : {"neck", "base"}) {
    SCOPED_TRACE(part);
    const Relation& r = relation(a, c.labels, "body", part);
    EXPECT_FALSE(r.kept[k_horizontal]) << r.variance.transpose();
    EXPECT_FALSE(r.kept[k_angle]) << r.variance.transpose();
    EXPECT_TRUE(r.kept[k_vertical]) << r.variance.transpose();
    EXPECT_TRUE(r.kept[k_scale]) << r.variance.transpose();
    EXPECT_NE(r.mode, ParameterMode::none);
  }
  // Handles vary in number: 0..4 per shape.
  const Relation& h = relation(a, c.labels, "body", "handle");
  EXPECT_EQ(h.edges_per_shape_min, 0);
  EXPECT_EQ(h.edges_per_shape_max, 4);
}

TEST(SampleStructure, RealChairsBackSeatAndLegsSeatRelations) {
  PARTSYNTH_REQUIRE_DATASET(partsynth::testing::coseg_chairs_dir());
  const Collection c = partsynth::testing::coseg_chairs();
  const CollectionAnalysis a = analyze(c);
  const Relation& legs = relation(a, c.labels, "legs", "seat");
  EXPECT_EQ(legs.edges.size(), 72u);  // THESIS-NOTES 9: 72 legs–seat edges
  EXPECT_TRUE(legs.kept[k_horizontal]);
  EXPECT_TRUE(legs.kept[k_scale]);
  // Horizontal distance and scale have the largest variances of this relation.
  EXPECT_GT(legs.variance[k_scale], legs.variance[k_vertical]);
  EXPECT_GT(legs.variance[k_horizontal], legs.variance[k_vertical]);
  EXPECT_EQ(legs.mode, ParameterMode::two_pcs);  // standardized (THESIS-NOTES 1)
  const Relation& back = relation(a, c.labels, "back", "seat");
  EXPECT_EQ(back.edges.size(), 21u);  // 0.off and 22.off have no back
  EXPECT_NE(back.mode, ParameterMode::none);
  // Raw covariance PCA chooses one component for legs–seat (THESIS-NOTES 1).
  RelationOptions raw;
  raw.standardized = false;
  const auto raw_rel = fit_relations(a.graphs, a.features, raw);
  EXPECT_EQ(raw_rel[a.find_relation(*c.labels.find("legs"), *c.labels.find("seat"))].mode,
            ParameterMode::one_pc);
}

// Part exchange (thesis §4.5): alignment quality, mesh validity, provenance, re-exploration.
#include <gtest/gtest.h>

#include <set>

#include "../explore/explore_fixtures.h"
#include "partsynth/core/error.h"
#include "partsynth/explore/session.h"
#include "partsynth/synth/exchange_part.h"

namespace partsynth {
namespace {

int find_shape(const CollectionContext& ctx, int after, const std::string& label, int count,
               const std::string& other = "", int other_count = -1) {
  for (int i = after + 1; i < ctx.num_shapes(); ++i)
    if (testing::parts_with_label(ctx, i, label) == count &&
        (other.empty() || testing::parts_with_label(ctx, i, other) == other_count))
      return i;
  return -1;
}

/// Mesh and per-face data consistent; faces of every part are its label's.
void expect_valid(const SessionShape& s) {
  const SessionGeometry& g = *s.geometry;
  ASSERT_GT(g.mesh.num_faces(), 0);
  ASSERT_TRUE(g.mesh.V.allFinite());
  EXPECT_GE(g.mesh.F.minCoeff(), 0);
  EXPECT_LT(g.mesh.F.maxCoeff(), g.mesh.num_vertices());
  ASSERT_EQ(g.labels.size(), g.mesh.num_faces());
  ASSERT_EQ(g.part_of_face.size(), g.mesh.num_faces());
  ASSERT_EQ(g.provenance.size(), static_cast<size_t>(g.mesh.num_faces()));
  std::vector<int> covered(static_cast<size_t>(g.mesh.num_faces()), 0);
  for (int p = 0; p < s.num_parts(); ++p)
    for (int f : s.graph.parts[p].faces) {
      ASSERT_EQ(g.part_of_face[f], p);
      ASSERT_EQ(g.labels[f], s.graph.parts[p].label);
      ++covered[f];
    }
  for (int f = 0; f < g.mesh.num_faces(); ++f)
    EXPECT_EQ(covered[f], g.part_of_face[f] >= 0 ? 1 : 0);
  for (const AdjacencyEdge& e : s.graph.adjacency) {
    EXPECT_LT(s.graph.parts[e.p].label, s.graph.parts[e.q].label);
    EXPECT_TRUE(e.contact.vectors.allFinite());
  }
  EXPECT_EQ(s.parameters.size(), s.graph.adjacency.size());
  EXPECT_EQ(s.display_obbs.size(), s.graph.parts.size());
  // Every face keeps a source.
  for (const FaceSource& f : g.provenance) EXPECT_GE(f.shape, 0);
}

void expect_good_quality(const ExchangeResult& r) {
  ASSERT_FALSE(r.quality.empty());
  for (const ExchangeQuality& q : r.quality) {
    EXPECT_LT(q.center_gap, 1e-9);
    EXPECT_LT(q.normal_angle, 1e-6);
    EXPECT_LE(q.surface_gap, 0.01) << "part " << q.part;
    EXPECT_TRUE(q.same_side) << "part " << q.part;
  }
}

TEST(Exchange, LegsOfAnotherChairReplaceAllSymmetricLegs) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int start = find_shape(*ctx, -1, "legs", 4);
  const int donor = find_shape(*ctx, start, "legs", 4);
  ASSERT_GE(donor, 0);
  Session s(ctx);
  s.select_shape(start);
  s.select_edge("legs", "seat");
  const int legs_before = static_cast<int>(resolve_parts(s.shape(), *ctx, "legs").size());
  const ExchangeResult r = exchange_part(s, donor);
  EXPECT_EQ(r.donor_shape, donor);
  EXPECT_EQ(r.replaced_parts.size(), 4u);
  EXPECT_EQ(r.new_parts.size(), 4u);
  expect_valid(s.shape());
  expect_good_quality(r);
  EXPECT_EQ(static_cast<int>(resolve_parts(s.shape(), *ctx, "legs").size()), legs_before);
  for (int p : r.new_parts) {
    EXPECT_EQ(s.shape().part_origin[p].shape, donor);
    EXPECT_TRUE(s.shape().part_origin[p].exchanged);
    for (int f : s.shape().graph.parts[p].faces)
      ASSERT_EQ(s.shape().geometry->provenance[f].shape, donor);
  }
  // The new legs stay symmetric to each other and touch the seat.
  EXPECT_EQ(s.shape().graph.symmetric_group(r.new_parts[0]).size(), 4u);
  EXPECT_EQ(s.shape().graph.adjacency.size(), ctx->analysis.graphs[start].adjacency.size());
  // The result can be explored again: the exchanged edge is selected, new parameters apply.
  ASSERT_TRUE(s.selection().has_value());
  EXPECT_EQ(moving_part(s.shape().graph, *s.selection()), r.new_parts[0]);
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]];
  const ParameterEdit e = s.set_parameters((rel.score_min + rel.score_max) / 2);
  EXPECT_EQ(e.moves.size(), 4u);
  BestFitOptions o;
  o.all_relations = true;
  EXPECT_EQ(s.best_fit_shapes(o).size(), 5u);
  // An exchanged part can be exchanged again.
  const int donor2 = find_shape(*ctx, donor, "legs", 4);
  ASSERT_GE(donor2, 0);
  const ExchangeResult again = exchange_part(s, donor2);
  expect_valid(s.shape());
  expect_good_quality(again);
  EXPECT_EQ(again.new_parts.size(), 4u);
  for (int p : again.new_parts) EXPECT_EQ(s.shape().part_origin[p].shape, donor2);
  // Undo returns to the original legs.
  s.undo();
  s.undo();
  s.undo();
  EXPECT_EQ(s.shape().part_origin[resolve_parts(s.shape(), *ctx, "legs")[0]].shape, start);
}

// Figure 4.8 continued: the proxy back of a backless chair is exchanged for a real back, scaled
// by the anchors' sizes (the proxy's contact is only an OBB estimate).
TEST(Exchange, ProxyBackIsReplacedByARealBack) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int bench = find_shape(*ctx, -1, "back", 0);
  const int donor = find_shape(*ctx, -1, "back", 1);
  ASSERT_GE(bench, 0);
  Session s(ctx);
  s.select_shape(bench);
  const int leg = resolve_parts(s.shape(), *ctx, "legs")[0];
  const int seat = resolve_parts(s.shape(), *ctx, "seat")[0];
  const Obb& so = s.shape().graph.parts[seat].obb;
  const Obb& lo = s.shape().graph.parts[leg].obb;
  const double seat_top =
      so.center.y() + so.half_extents.cwiseProduct(so.axes.row(1).transpose().cwiseAbs()).sum();
  const double leg_half = lo.half_extents.cwiseProduct(lo.axes.row(1).transpose().cwiseAbs()).sum();
  const Eigen::Vector3d t(so.center.x() - lo.center.x(), seat_top + leg_half - 0.01 - lo.center.y(),
                          so.center.z() - lo.center.z());
  s.copy_part(leg, seat, Similarity::about(lo.center, 1.0, Eigen::Matrix3d::Identity(), t),
              ctx->label_index("back"));
  const ExchangeResult r = exchange_part(s, donor);
  ASSERT_EQ(r.quality.size(), 1u);
  EXPECT_EQ(r.quality[0].scale_mode, ExchangeScale::anchor_size);
  EXPECT_LT(r.quality[0].center_gap, 1e-9);
  EXPECT_TRUE(r.quality[0].same_side);
  expect_valid(s.shape());
  const int back = resolve_parts(s.shape(), *ctx, "back")[0];
  EXPECT_EQ(s.shape().part_origin[back].shape, donor);
  // With the thesis's contact-diameter scaling the leg-sized contact shrinks the back.
  ExchangeOptions o;
  o.scale = ExchangeScale::contact_diameter;
  s.undo();
  const ExchangeResult tiny = exchange_part(s, donor, o);
  EXPECT_LT(tiny.quality[0].scale, r.quality[0].scale);
}

TEST(Exchange, RejectsDonorsWithoutTheLabels) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int start = find_shape(*ctx, -1, "back", 1);
  const int bench = find_shape(*ctx, -1, "back", 0);
  ASSERT_GE(bench, 0);
  Session s(ctx);
  s.select_shape(start);
  s.select_edge("back", "seat");
  EXPECT_THROW(exchange_part(s, bench), UsageError);
  EXPECT_THROW(exchange_part(s, 100000), UsageError);
  EXPECT_EQ(s.history_size(), 2);  // nothing committed
}

// Figure 6.10: legs from one donor, then the back from another: three sources, tight contacts.
TEST(Exchange, LegsThenBackFromTwoDonors) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int start = find_shape(*ctx, -1, "legs", 4, "back", 1);
  const int donor_legs = find_shape(*ctx, start, "legs", 4);
  const int donor_back = find_shape(*ctx, donor_legs, "back", 1);
  ASSERT_GE(donor_back, 0);
  Session s(ctx);
  s.select_shape(start);
  s.select_edge("legs", "seat");
  const ExchangeResult legs = exchange_part(s, donor_legs);
  expect_good_quality(legs);
  s.select_edge("back", "seat");
  const ExchangeResult back = exchange_part(s, donor_back);
  expect_good_quality(back);
  expect_valid(s.shape());
  std::set<int> sources;
  for (const FaceSource& f : s.shape().geometry->provenance) sources.insert(f.shape);
  EXPECT_EQ(sources, (std::set<int>{start, donor_legs, donor_back}));
}

}  // namespace
}  // namespace partsynth

// The thesis's exploration scenarios on sample families (thesis §6.1, Figures 4.8, 6.8, 6.9).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <numbers>

#include "explore_fixtures.h"
#include "partsynth/explore/copy_part.h"
#include "partsynth/explore/session.h"

namespace partsynth {
namespace {

int first_shape(const CollectionContext& ctx,
                const std::vector<std::pair<std::string, int>>& want) {
  for (int i = 0; i < ctx.num_shapes(); ++i) {
    bool ok = true;
    for (const auto& [label, n] : want) ok &= testing::parts_with_label(ctx, i, label) == n;
    if (ok) return i;
  }
  return -1;
}

/// Bounding box of a part's vertices in the session mesh.
Eigen::AlignedBox3d part_box(const SessionShape& s, int p) {
  Eigen::AlignedBox3d b;
  const Mesh& m = s.mesh();
  for (int f : s.graph.parts[p].faces)
    for (int k = 0; k < 3; ++k) b.extend(Eigen::Vector3d(m.V.row(m.F(f, k)).transpose()));
  return b;
}

std::string describe(const CollectionContext& ctx, const std::vector<ShapeFit>& fits,
                     const std::string& label) {
  std::string s;
  for (const auto& f : fits)
    s += ctx.shapes[f.shape].name + "(" + label + "=" +
         std::to_string(testing::parts_with_label(ctx, f.shape, label)) +
         ", d=" + std::to_string(f.distance) + ") ";
  return s;
}

// Figure 6.8: with ω = 100 the part count dominates. A vase with two handles finds two-handle
// vases; after removing both handles, handle-less vases.
TEST(Scenario, VaseHandleCountWithLargeOmega) {
  const auto ctx = testing::sample_context(sample::Family::vases, 60);
  const int v = first_shape(*ctx, {{"handle", 2}, {"neck", 1}, {"base", 1}});
  ASSERT_GE(v, 0) << "no two-handle vase with neck and base in the sample";
  Session s(ctx);
  s.select_shape(v);
  // Alter the neck and the base as in the thesis's steps.
  s.select_edge("neck", "body");
  s.set_parameters(ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]].score_max *
                   0.5);
  s.select_edge("base", "body");
  s.set_parameters(ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]].score_min *
                   0.5);
  BestFitOptions o;
  o.all_relations = true;
  o.omega = 100;
  o.k = 3;  // the 60-vase sample has 4 vases with two handles on the body only
  o.exclude_shape = v;
  const auto with = s.best_fit_shapes(o);
  ASSERT_EQ(with.size(), 3u);
  for (const auto& f : with)
    EXPECT_EQ(testing::parts_with_label(*ctx, f.shape, "handle"), 2)
        << describe(*ctx, with, "handle");
  // Remove both handles (thesis: the second row of Figure 6.8).
  for (;;) {
    int handle = -1;
    for (int p = 0; p < s.shape().num_parts() && handle < 0; ++p)
      if (s.shape().graph.parts[p].label == ctx->label_index("handle")) handle = p;
    if (handle < 0) break;
    s.delete_part(handle);
  }
  const auto without = s.best_fit_shapes(o);
  ASSERT_EQ(without.size(), 3u);
  for (const auto& f : without)
    EXPECT_EQ(testing::parts_with_label(*ctx, f.shape, "handle"), 0)
        << describe(*ctx, without, "handle");
}

// Figure 4.8: a chair without a back; a leg copied onto the rear of the seat and relabeled as a
// back (a proxy) turns the best fits into chairs with backs.
TEST(Scenario, ProxyBackFindsChairsWithBacks) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int bench = first_shape(*ctx, {{"back", 0}});
  ASSERT_GE(bench, 0) << "the sample has no chair without a back";
  Session s(ctx);
  s.select_shape(bench);
  BestFitOptions o;
  o.all_relations = true;
  o.k = 5;
  o.exclude_shape = bench;
  const auto before = s.best_fit_shapes(o);
  const int leg = resolve_parts(s.shape(), *ctx, "legs")[0];
  const int seat = resolve_parts(s.shape(), *ctx, "seat")[0];
  const Eigen::AlignedBox3d sb = part_box(s.shape(), seat), lb = part_box(s.shape(), leg);
  // Stand the copy on the rear of the seat top (the back is at -z), 1 cm deep.
  const Eigen::Vector3d target(sb.center().x(), sb.max().y() + lb.sizes().y() / 2 - 0.01,
                               sb.min().z() + 0.1 * sb.sizes().z());
  const Similarity T = transform_about_part(s.shape(), leg, target - lb.center());
  const PartEdit copy = s.copy_part(leg, seat, T);
  s.relabel_part(copy.added_parts[0], ctx->label_index("back"));
  EXPECT_EQ(count_edges(s.shape(), ctx->label_index("back"), ctx->label_index("seat")), 1);
  const auto after = s.best_fit_shapes(o);
  ASSERT_EQ(after.size(), 5u);
  for (const auto& f : after)
    EXPECT_EQ(testing::parts_with_label(*ctx, f.shape, "back"), 1)
        << "before: " << describe(*ctx, before, "back")
        << "\nafter: " << describe(*ctx, after, "back");
}

// Figure 6.9: a candelabrum without a handle gains one through a proxy (a copied candle relabeled
// as a handle, placed at the side of the base); the best fits then have handles.
TEST(Scenario, ProxyHandleFindsCandelabraWithHandles) {
  const auto ctx = testing::sample_context(sample::Family::candelabra, 28);
  const int c = first_shape(*ctx, {{"handle", 0}});
  ASSERT_GE(c, 0) << "the sample has no candelabrum without a handle";
  Session s(ctx);
  s.select_shape(c);
  BestFitOptions o;
  o.all_relations = true;
  o.k = 3;
  o.exclude_shape = c;
  const auto before = s.best_fit_shapes(o);
  const int candle = resolve_parts(s.shape(), *ctx, "candle")[0];
  const int base = resolve_parts(s.shape(), *ctx, "base")[0];
  const Eigen::AlignedBox3d bb = part_box(s.shape(), base), cb = part_box(s.shape(), candle);
  // Lay the candle on its side and push it into the side of the base, halfway up.
  const Eigen::Matrix3d R = axis_angle_rotation(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2);
  const Eigen::Vector3d target(bb.max().x() + 0.3 * cb.sizes().y(),
                               bb.min().y() + 0.5 * bb.sizes().y(), bb.center().z());
  const Similarity T =
      transform_about_part(s.shape(), candle, target - s.shape().graph.parts[candle].obb.center, R);
  const PartEdit copy = s.copy_part(candle, base, T, ctx->label_index("handle"));
  EXPECT_EQ(count_edges(s.shape(), ctx->label_index("base"), ctx->label_index("handle")), 1);
  // "Immediately the best fitting shape changes and now shows a candelabra that also has a handle."
  const auto after = s.best_fit_shapes(o);
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(testing::parts_with_label(*ctx, after[0].shape, "handle"), 1)
      << "before: " << describe(*ctx, before, "handle")
      << "\nafter: " << describe(*ctx, after, "handle");
  EXPECT_EQ(testing::parts_with_label(*ctx, before[0].shape, "handle"), 0);
}

}  // namespace
}  // namespace partsynth

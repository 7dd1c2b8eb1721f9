// Part edits (thesis §4.4.2): delete edges and parts, copy parts with OBB contacts, relabel.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "explore_fixtures.h"
#include "partsynth/core/error.h"
#include "partsynth/explore/contact_from_obbs.h"
#include "partsynth/explore/copy_part.h"
#include "partsynth/explore/delete_edge.h"
#include "partsynth/explore/relabel_part.h"
#include "partsynth/explore/session.h"

namespace partsynth {
namespace {

Obb edit_box(const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
  Obb b;
  b.center = c;
  b.half_extents = h;
  b.variances = h.cwiseProduct(h) / 3.0;
  return b;
}

TEST(ContactFromObbs, LegThroughTheBottomOfASeat) {
  const Obb seat = edit_box({0, 1, 0}, {1, 0.1, 0.8});
  const Obb leg = edit_box({0.5, 0.5, 0.3}, {0.05, 0.45, 0.05});  // top at 0.95: 0.05 into the seat
  const auto pts = obb_edge_face_crossings(leg, seat);
  ASSERT_EQ(pts.size(), 4u);  // the leg's 4 vertical edges cross the seat's bottom face
  for (const auto& p : pts) EXPECT_NEAR(p.y(), 0.9, 1e-12);
  Contact c;
  ASSERT_TRUE(contact_from_obbs(leg, seat, c));
  EXPECT_NEAR((c.center - Eigen::Vector3d(0.5, 0.9, 0.3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(c.normal().y()), 1.0, 1e-12);
  EXPECT_LT(c.normal().dot(leg.center - seat.center), 0.0 + 1e-12 + 1.0);  // oriented q → p
  EXPECT_GE(c.normal().dot(leg.center - seat.center), 0.0);
  EXPECT_NEAR(c.diameter, std::sqrt(2.0) * 0.1, 1e-12);
}

TEST(ContactFromObbs, SeparatedBoxesHaveNoContact) {
  const Obb a = edit_box({0, 0, 0}, {1, 1, 1}), b = edit_box({3, 0, 0}, {1, 1, 1});
  Contact c;
  int n = -1;
  EXPECT_FALSE(contact_from_obbs(a, b, c, &n));
  EXPECT_EQ(n, 0);
}

int first_shape_with(const CollectionContext& ctx, const std::string& label, int count) {
  for (int i = 0; i < ctx.num_shapes(); ++i)
    if (testing::parts_with_label(ctx, i, label) == count) return i;
  return -1;
}

TEST(DeleteEdge, RemovingAHandleEdgeRemovesTheHandle) {
  const auto ctx = testing::sample_context(sample::Family::vases, 60);
  const int v = first_shape_with(*ctx, "handle", 2);
  ASSERT_GE(v, 0);
  Session s(ctx);
  s.select_shape(v);
  const int faces = s.shape().mesh().num_faces();
  const int parts = s.shape().num_parts();
  const std::vector<int> handles = resolve_parts(s.shape(), *ctx, "handle");
  const int handle_faces = static_cast<int>(s.shape().graph.parts[handles[0]].faces.size());
  const int edges_of_handle = static_cast<int>(edges_of_part(s.shape().graph, handles[0]).size());
  // Delete every edge of the first handle.
  PartEdit last;
  for (int i = 0; i < edges_of_handle; ++i) {
    const int h = resolve_parts(s.shape(), *ctx, "handle")[0];
    const AdjacencyEdge& e = s.shape().graph.adjacency[edges_of_part(s.shape().graph, h)[0]];
    s.select_edge(h, e.p == h ? e.q : e.p);
    last = s.delete_selected_edge();
  }
  EXPECT_EQ(last.removed_parts.size(), 1u);
  EXPECT_EQ(s.shape().num_parts(), parts - 1);
  EXPECT_EQ(s.shape().mesh().num_faces(), faces - handle_faces);
  EXPECT_EQ(resolve_parts(s.shape(), *ctx, "handle").size(), 1u);
  // Per-face data stays consistent.
  const SessionGeometry& g = *s.shape().geometry;
  ASSERT_EQ(g.provenance.size(), static_cast<size_t>(g.mesh.num_faces()));
  for (int p = 0; p < s.shape().num_parts(); ++p)
    for (int f : s.shape().graph.parts[p].faces) {
      ASSERT_EQ(g.part_of_face[f], p);
      ASSERT_EQ(g.labels[f], s.shape().graph.parts[p].label);
      ASSERT_EQ(g.provenance[f].shape, v);
    }
  EXPECT_LE(g.mesh.F.maxCoeff(), g.mesh.num_vertices() - 1);
  // Undo brings the handle back.
  for (int i = 0; i < 2 * edges_of_handle; ++i) s.undo();
  EXPECT_EQ(s.shape().num_parts(), parts);
}

TEST(DeleteEdge, RefusedBelowTheCollectionMinimum) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int r = ctx->analysis.find_relation(ctx->label_index("seat"), ctx->label_index("legs"));
  ASSERT_EQ(ctx->analysis.relations[r].edges_per_shape_min, 1);
  const int pedestal = first_shape_with(*ctx, "legs", 1);
  ASSERT_GE(pedestal, 0) << "the sample should have pedestal chairs";
  Session s(ctx);
  s.select_shape(pedestal);
  s.select_edge("legs", "seat");
  try {
    s.delete_selected_edge();
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("between 1 and"), std::string::npos) << e.what();
  }
  const int legs = resolve_parts(s.shape(), *ctx, "legs")[0];
  EXPECT_THROW(s.delete_part(legs), UsageError);
}

TEST(CopyPart, CopiedLegGetsAnObbContact) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int chair = first_shape_with(*ctx, "legs", 4);
  ASSERT_GE(chair, 0);
  Session s(ctx);
  s.select_shape(chair);
  const int leg = resolve_parts(s.shape(), *ctx, "legs")[0];
  const int seat = resolve_parts(s.shape(), *ctx, "seat")[0];
  const SessionShape before = s.shape();
  // Move the copy halfway towards the seat center (still under the seat).
  const Eigen::Vector3d to_center =
      before.graph.parts[seat].obb.center - before.graph.parts[leg].obb.center;
  const Similarity T = transform_about_part(
      before, leg, Eigen::Vector3d(0.5 * to_center.x(), 0, 0.5 * to_center.z()));
  const PartEdit edit = s.copy_part(leg, seat, T);
  ASSERT_EQ(edit.added_parts.size(), 1u);
  ASSERT_EQ(edit.added_edges.size(), 1u);
  const SessionShape& now = s.shape();
  const int copy = edit.added_parts[0];
  EXPECT_EQ(now.num_parts(), before.num_parts() + 1);
  EXPECT_EQ(now.graph.parts[copy].label, before.graph.parts[leg].label);
  EXPECT_TRUE(now.part_origin[copy].copy);
  EXPECT_EQ(now.graph.parts[copy].faces.size(), before.graph.parts[leg].faces.size());
  const AdjacencyEdge& e = now.graph.adjacency[edit.added_edges[0]];
  EXPECT_EQ(e.kind, AdjacencyKind::user);
  EXPECT_GE(e.contact.num_points, 3);
  EXPECT_EQ(e.p, seat);  // seat < legs in label order
  EXPECT_EQ(count_edges(now, now.graph.parts[seat].label, now.graph.parts[leg].label),
            count_edges(before, before.graph.parts[seat].label, before.graph.parts[leg].label) + 1);
  // The copy's faces are the leg's faces, moved; provenance points at the source faces.
  const SessionGeometry& g = *now.geometry;
  for (size_t i = 0; i < now.graph.parts[copy].faces.size(); ++i) {
    const int f = now.graph.parts[copy].faces[i], f0 = before.graph.parts[leg].faces[i];
    EXPECT_EQ(g.provenance[f].face, before.geometry->provenance[f0].face);
    const Eigen::Vector3d a = g.mesh.V.row(g.mesh.F(f, 0)).transpose();
    const Eigen::Vector3d b = before.mesh().V.row(before.mesh().F(f0, 0)).transpose();
    ASSERT_NEAR((a - T.apply(b)).norm(), 0.0, 1e-12);
  }
  // The new edge has parameters from the geometry, and is selected.
  ASSERT_TRUE(s.selection().has_value());
  EXPECT_EQ(s.selection()->edge, edit.added_edges[0]);
  EXPECT_EQ(moving_part(now.graph, *s.selection()), copy);
}

TEST(CopyPart, RejectsPlacementsWithoutContactAndBadTransforms) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  Session s(ctx);
  s.select_shape(0);
  const int leg = resolve_parts(s.shape(), *ctx, "legs")[0];
  const int seat = resolve_parts(s.shape(), *ctx, "seat")[0];
  try {
    s.copy_part(leg, seat, transform_about_part(s.shape(), leg, Eigen::Vector3d(10, 0, 0)));
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3"), std::string::npos) << e.what();
  }
  Similarity shear;
  shear.rotation(0, 1) = 0.3;
  EXPECT_THROW(s.copy_part(leg, seat, shear), UsageError);
  EXPECT_THROW(s.copy_part(leg, leg, Similarity{}), UsageError);
  EXPECT_THROW(s.copy_part(leg, seat, Similarity{}, ctx->label_index("seat")), UsageError);
  EXPECT_EQ(s.history_size(), 1);  // nothing was recorded
}

TEST(RelabelPart, OnlyCopiesAndEdgesAreReoriented) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const int bench = first_shape_with(*ctx, "back", 0);
  ASSERT_GE(bench, 0) << "the sample should have a chair without a back";
  Session s(ctx);
  s.select_shape(bench);
  const int leg = resolve_parts(s.shape(), *ctx, "legs")[0];
  const int seat = resolve_parts(s.shape(), *ctx, "seat")[0];
  EXPECT_THROW(s.relabel_part(leg, ctx->label_index("back")), UsageError);
  const Eigen::Vector3d up =
      s.shape().graph.parts[seat].obb.center - s.shape().graph.parts[leg].obb.center;
  const PartEdit copy =
      s.copy_part(leg, seat, transform_about_part(s.shape(), leg, Eigen::Vector3d(0, up.y(), 0)));
  const int p = copy.added_parts[0];
  s.relabel_part(p, ctx->label_index("back"));
  const SessionShape& now = s.shape();
  EXPECT_EQ(now.graph.parts[p].label, ctx->label_index("back"));
  const AdjacencyEdge& e = now.graph.adjacency[copy.added_edges[0]];
  EXPECT_EQ(e.p, p);  // back < seat
  EXPECT_EQ(e.q, seat);
  EXPECT_GE(
      e.contact.normal().dot(now.graph.parts[e.p].obb.center - now.graph.parts[e.q].obb.center),
      0.0);
  EXPECT_NEAR(e.contact.vectors.determinant(), 1.0, 1e-12);
  EXPECT_EQ(now.edge_relation[copy.added_edges[0]],
            ctx->analysis.find_relation(ctx->label_index("back"), ctx->label_index("seat")));
  for (int f : now.graph.parts[p].faces)
    ASSERT_EQ(now.geometry->labels[f], ctx->label_index("back"));
  // The selection still names the copy and the seat.
  ASSERT_TRUE(s.selection().has_value());
  EXPECT_EQ(moving_part(now.graph, *s.selection()), p);
}

}  // namespace
}  // namespace partsynth

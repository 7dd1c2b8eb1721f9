// Parameter edits (thesis §4.4.1): symmetric propagation, clamping, gizmo round trip.
#include "partsynth/explore/edit_parameters.h"

#include <gtest/gtest.h>

#include <cmath>

#include "explore_fixtures.h"
#include "partsynth/core/error.h"
#include "partsynth/explore/explore_json.h"
#include "partsynth/explore/session.h"
#include "test_meshes.h"

namespace partsynth {
namespace {

/// Hand-made "tables": a seat box (label 1) on four leg boxes (label 2) at its corners, with
/// seat size, leg spread and leg thickness varying over the collection.
std::shared_ptr<const CollectionContext> tables() {
  static std::shared_ptr<const CollectionContext> ctx = [] {
    Collection c;
    c.family = "tables";
    c.labels.add("top");
    c.labels.add("seat");
    c.labels.add("legs");
    for (int i = 0; i < 10; ++i) {
      Shape s;
      s.name = "table_" + std::to_string(i);
      const double w = 0.3 + 0.1 * i, spread = (0.2 + 0.1 * ((i * 3) % 8)) * w,
                   t = 0.02 + 0.012 * ((i * 7) % 5);
      const double h = 0.3 + 0.07 * ((i * 3) % 10);
      testing::append_part(s, testing::box_mesh({0, h, 0}, {w, 0.03, w * 0.8}), 1);
      for (int k = 0; k < 4; ++k) {
        const double x = (k & 1) ? spread : -spread, z = (k & 2) ? spread * 0.8 : -spread * 0.8;
        testing::append_part(
            s, testing::box_mesh({x, (h - 0.03 + 0.005) / 2, z}, {t, (h - 0.03 + 0.005) / 2, t}),
            2);
      }
      c.shapes.push_back(std::move(s));
    }
    CollectionAnalysis a = analyze_collection(c);
    return std::make_shared<const CollectionContext>(
        make_collection_context(std::move(c), std::move(a)));
  }();
  return ctx;
}

TEST(EditParameters, HandMadeTablesHaveASymmetricLegsSeatRelation) {
  const auto ctx = tables();
  const int r = ctx->analysis.find_relation(1, 2);
  ASSERT_GE(r, 0);
  EXPECT_EQ(ctx->analysis.relations[r].edges.size(), 40u);
  EXPECT_GT(ctx->analysis.relations[r].num_params, 0) << ctx->analysis.relations[r].note;
  const ShapeGraph& g = ctx->analysis.graphs[3];
  ASSERT_EQ(g.parts.size(), 5u);
  ASSERT_EQ(g.adjacency.size(), 4u);
  EXPECT_EQ(g.symmetric_group(1).size(), 4u) << "legs should be symmetric";
}

TEST(EditParameters, DeltaYPropagatesToEdgesOfSymmetricParts) {
  const auto ctx = tables();
  Session s(ctx);
  s.select_shape("table_3");
  const EdgeSelection sel = s.select_edge("legs", "seat");  // legs move
  ASSERT_TRUE(sel.reversed);
  const SessionShape before = s.shape();
  const int r = before.edge_relation[sel.edge];
  const Relation& rel = ctx->analysis.relations[r];
  Eigen::VectorXd y = before.parameters[sel.edge];
  const Eigen::VectorXd dy = 0.2 * (rel.score_max - rel.score_min);
  y += dy;
  y = rel.clamp_scores(y);
  const ParameterEdit edit = s.set_parameters(y);
  ASSERT_EQ(edit.edges.size(), 4u);
  EXPECT_EQ(edit.edges[0], sel.edge);
  ASSERT_EQ(edit.moves.size(), 4u);  // every leg's OBB moves
  for (int e : edit.edges) {
    const Eigen::VectorXd expected = rel.clamp_scores(before.parameters[e] + edit.delta);
    EXPECT_NEAR((s.shape().parameters[e] - expected).norm(), 0.0, 1e-15) << "edge " << e;
  }
  for (const ObbMove& m : edit.moves) {
    EXPECT_EQ(ctx->labels.names[s.shape().graph.parts[m.part].label], "legs");
    EXPECT_EQ(m.anchor, 0);  // the seat
    EXPECT_NEAR((m.features - s.shape().features[m.edge]).cwiseAbs().maxCoeff(), 0.0, 1e-9);
    EXPECT_NEAR((s.shape().display_obbs[m.part].center - m.obb.center).norm(), 0.0, 0.0);
  }
  // The mesh does not move: only the drawn OBBs do.
  EXPECT_EQ(s.shape().geometry, before.geometry);
}

TEST(EditParameters, SelectingTheOtherWayMovesTheOtherPart) {
  const auto ctx = tables();
  Session s(ctx);
  s.select_shape("table_3");
  const EdgeSelection sel = s.select_edge("seat", "legs");  // the seat moves
  ASSERT_FALSE(sel.reversed);
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[sel.edge]];
  Eigen::VectorXd y = s.shape().parameters[sel.edge] + 0.1 * (rel.score_max - rel.score_min);
  const ParameterEdit edit = s.set_parameters(rel.clamp_scores(y));
  EXPECT_EQ(edit.edges.size(), 4u);  // parameters are the same whichever way the edge is picked
  ASSERT_EQ(edit.moves.size(), 1u);
  EXPECT_EQ(edit.moves[0].part, 0);
}

TEST(EditParameters, ValuesOutsideTheRangeAreClampedWithANotice) {
  const auto ctx = tables();
  Session s(ctx);
  s.select_shape("table_0");
  s.select_edge("legs", "seat");
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]];
  Eigen::VectorXd y = rel.score_max.array() + 5.0;
  const ParameterEdit edit = s.set_parameters(y);
  EXPECT_TRUE(edit.clamped);
  ASSERT_FALSE(edit.notices.empty());
  EXPECT_NE(edit.notices[0].find("clamped"), std::string::npos);
  EXPECT_NEAR((edit.parameters - rel.score_max).norm(), 0.0, 0.0);
  // Visualised features stay in the relation's feature range.
  for (int e : edit.edges) {
    const Eigen::Vector4d x = s.shape().features[e];
    EXPECT_TRUE(((x - rel.feature_min).array() >= -1e-15).all() &&
                ((rel.feature_max - x).array() >= -1e-15).all());
  }
}

TEST(EditParameters, BadRequestsThrowUsageErrors) {
  const auto ctx = tables();
  Session s(ctx);
  EXPECT_THROW(s.select_edge(0, 1), UsageError);  // no shape yet
  EXPECT_THROW(s.select_shape("no_such_table"), UsageError);
  s.select_shape("table_0");
  EXPECT_THROW(s.set_parameters(Eigen::VectorXd::Zero(1)), UsageError);  // no edge selected
  EXPECT_THROW(s.select_edge(1, 2), UsageError);                         // two legs: not adjacent
  EXPECT_THROW(s.select_edge(0, 9), UsageError);                         // out of range
  EXPECT_THROW(s.select_edge("top", "seat"), UsageError);                // no part labeled top
  s.select_edge(1, 0);
  const int np = ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]].num_params;
  EXPECT_THROW(s.set_parameters(Eigen::VectorXd::Zero(np + 1)), UsageError);
  EXPECT_THROW(s.set_parameters(Eigen::VectorXd::Constant(np, std::nan(""))), UsageError);
}

// parameters → OBB → parameters is the identity inside the range (both pick orders, many edges).
TEST(EditParameters, GizmoRoundTripReturnsTheSameParameters) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  int tested = 0;
  for (int shape = 0; shape < 12; ++shape) {
    const SessionShape base = session_shape_from_collection(*ctx, shape);
    for (int e = 0; e < base.num_edges(); ++e) {
      const int r = base.edge_relation[e];
      if (r < 0 || ctx->analysis.relations[r].num_params == 0) continue;
      const Relation& rel = ctx->analysis.relations[r];
      for (bool reversed : {false, true}) {
        for (double f : {-0.15, 0.1, 0.2}) {
          SessionShape s = base;
          const EdgeSelection sel{e, reversed};
          const Eigen::VectorXd y =
              rel.clamp_scores(s.parameters[e] + f * (rel.score_max - rel.score_min));
          if (((y - rel.score_min).array() <= 0).any() || ((rel.score_max - y).array() <= 0).any())
            continue;  // on the boundary rounding may clamp
          const Eigen::Vector4d raw =
              s.base_features[e] + rel.feature_change(y - s.base_parameters[e]);
          if ((rel.clamp_features(raw) - raw).cwiseAbs().maxCoeff() > 0)
            continue;  // picture clamped
          const ParameterEdit a = set_edge_parameters(s, *ctx, sel, y);
          ASSERT_FALSE(a.moves.empty());
          ASSERT_EQ(a.moves[0].edge, e);
          const ParameterEdit b = parameters_from_obb(s, *ctx, sel, a.moves[0].obb);
          EXPECT_NEAR((b.parameters - y).cwiseAbs().maxCoeff(), 0.0, 1e-9)
              << "shape " << shape << " edge " << e << " reversed " << reversed << " f " << f;
          EXPECT_FALSE(b.clamped);
          ++tested;
        }
      }
    }
  }
  EXPECT_GT(tested, 40);
}

// A gizmo transform outside the range is clamped and the OBB re-derived from the clamped values.
TEST(EditParameters, GizmoClampsAndRederivesTheObb) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  Session s(ctx);
  s.select_shape(0);
  s.select_edge("back", "seat");
  const int m = moving_part(s.shape().graph, *s.selection());
  Similarity far;
  far.translation = Eigen::Vector3d(0, 5.0, 0);  // lift the back far above the seat
  const ParameterEdit edit = s.apply_gizmo(far);
  EXPECT_TRUE(edit.clamped);
  const Relation& rel = ctx->analysis.relations[s.shape().edge_relation[s.selection()->edge]];
  EXPECT_TRUE(((edit.parameters - rel.score_min).array() >= 0).all());
  EXPECT_TRUE(((rel.score_max - edit.parameters).array() >= 0).all());
  // The drawn OBB is the re-derived one, not the far-away gizmo box.
  EXPECT_LT((s.shape().display_obbs[m].center - s.shape().graph.parts[m].obb.center).norm(), 5.0);
}

TEST(Session, ShapeJsonListsPartsEdgesAndTheSelection) {
  const auto ctx = tables();
  Session s(ctx);
  s.select_shape("table_1");
  s.select_edge("legs", "seat");
  s.set_parameters(s.shape().parameters[s.selection()->edge]);
  const nlohmann::json j = session_shape_to_json(s.shape(), *ctx, &*s.selection());
  EXPECT_EQ(j["parts"].size(), 5u);
  EXPECT_EQ(j["edges"].size(), 4u);
  EXPECT_EQ(j["symmetry_groups"].size(), 1u);
  EXPECT_EQ(j["edges"][0]["relation"], "seat-legs");
  EXPECT_EQ(j["selection"]["anchor"], 0);
  EXPECT_TRUE(j["parts"][1].contains("display_obb"));
}

TEST(Session, UndoRedoRestoresStates) {
  const auto ctx = tables();
  Session s(ctx);
  s.select_shape("table_2");
  s.select_edge("legs", "seat");
  const Eigen::VectorXd y0 = s.shape().parameters[s.selection()->edge];
  s.set_parameters(y0.array() + 0.01);
  const Eigen::VectorXd y1 = s.shape().parameters[s.selection()->edge];
  EXPECT_GT((y1 - y0).norm(), 0.0);
  ASSERT_TRUE(s.undo());
  EXPECT_NEAR((s.shape().parameters[s.selection()->edge] - y0).norm(), 0.0, 0.0);
  ASSERT_TRUE(s.redo());
  EXPECT_NEAR((s.shape().parameters[s.selection()->edge] - y1).norm(), 0.0, 0.0);
  EXPECT_FALSE(s.redo());
  s.undo();
  s.undo();  // before the edge selection
  EXPECT_FALSE(s.selection().has_value());
  s.select_edge("seat", "legs");  // a new branch drops the redo tail
  EXPECT_FALSE(s.can_redo());
}

TEST(Session, MergeLastMakesSeveralEditsOneUndoStep) {
  const auto ctx = tables();
  Session s(ctx);
  s.select_shape("table_2");
  s.select_edge("legs", "seat");
  const Eigen::VectorXd y0 = s.shape().parameters[s.selection()->edge];
  const long added = s.states_added();
  for (int i = 1; i <= 5; ++i) s.set_parameters(y0.array() + 0.002 * i);
  const Eigen::VectorXd y5 = s.shape().parameters[s.selection()->edge];
  EXPECT_EQ(s.states_added(), added + 5);
  EXPECT_EQ(s.history_size(), 7);
  s.merge_last(4);  // the last state replaces the four before it
  EXPECT_EQ(s.history_size(), 3);
  EXPECT_EQ(s.cursor(), 2);
  EXPECT_NEAR((s.shape().parameters[s.selection()->edge] - y5).norm(), 0.0, 0.0);
  ASSERT_TRUE(s.undo());  // straight back to the edge selection
  EXPECT_NEAR((s.shape().parameters[s.selection()->edge] - y0).norm(), 0.0, 0.0);
  EXPECT_EQ(s.state().action, "select edge legs:seat");
  ASSERT_TRUE(s.redo());
  s.merge_last(10);  // at most every state before the current one
  EXPECT_EQ(s.history_size(), 1);
  EXPECT_FALSE(s.can_undo());
  EXPECT_EQ(s.states_added(), added + 5);
}

}  // namespace
}  // namespace partsynth

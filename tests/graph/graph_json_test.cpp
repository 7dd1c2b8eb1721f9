// The JSON form of shape graphs (graph/graph_json.cpp): an exact round trip of a built graph, and
// StoreError for stored documents that do not describe a graph.
#include "partsynth/graph/graph_json.h"

#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "partsynth/core/error.h"
#include "partsynth/graph/build_shape_graph.h"
#include "test_meshes.h"

using namespace partsynth;

namespace {

/// Four legs (label 0) under a seat (label 1): four adjacency edges with contacts.
ShapeGraph stool_graph() {
  Shape s;
  for (int i = 0; i < 4; ++i) {
    const double x = (i & 1) ? 0.4 : -0.4, z = (i & 2) ? 0.4 : -0.4;
    partsynth::testing::append_part(s, partsynth::testing::box_mesh({x, 0.2, z}, {0.04, 0.2, 0.04}),
                                    0);
  }
  partsynth::testing::append_part(s, partsynth::testing::box_mesh({0, 0.44, 0}, {0.5, 0.05, 0.5}),
                                  1);
  return build_shape_graph(s);
}

void expect_same_obb(const Obb& a, const Obb& b) {
  EXPECT_EQ(a.center, b.center);
  EXPECT_EQ(a.axes, b.axes);
  EXPECT_EQ(a.half_extents, b.half_extents);
  EXPECT_EQ(a.variances, b.variances);
}

}  // namespace

TEST(GraphJson, RoundTripIsExact) {
  ShapeGraph g = stool_graph();
  ASSERT_EQ(g.parts.size(), 5u);
  ASSERT_EQ(g.adjacency.size(), 4u);
  // Whatever symmetry detection found: one edge of every kind with a non-round error, a note.
  g.symmetry.push_back({0, 1, SymmetryKind::translational, 1.0 / 3.0});
  g.symmetry.push_back({0, 2, SymmetryKind::reflective, 0.1});
  g.symmetry.push_back({1, 3, SymmetryKind::rotational, 2e-17});
  g.notes.push_back("a note, with \"quotes\"");
  // Through the text form, as the database stores it.
  const ShapeGraph r = graph_from_json(nlohmann::json::parse(graph_to_json(g).dump()));
  ASSERT_EQ(r.parts.size(), g.parts.size());
  for (size_t i = 0; i < g.parts.size(); ++i) {
    EXPECT_EQ(r.parts[i].label, g.parts[i].label);
    EXPECT_EQ(r.parts[i].component, g.parts[i].component);
    EXPECT_EQ(r.parts[i].faces, g.parts[i].faces);
    expect_same_obb(r.parts[i].obb, g.parts[i].obb);
  }
  ASSERT_EQ(r.adjacency.size(), g.adjacency.size());
  for (size_t i = 0; i < g.adjacency.size(); ++i) {
    const AdjacencyEdge &a = g.adjacency[i], &b = r.adjacency[i];
    EXPECT_EQ(b.p, a.p);
    EXPECT_EQ(b.q, a.q);
    EXPECT_EQ(b.kind, a.kind);
    EXPECT_EQ(b.contact.center, a.contact.center);
    EXPECT_EQ(b.contact.vectors, a.contact.vectors);
    EXPECT_EQ(b.contact.eigenvalues, a.contact.eigenvalues);
    EXPECT_EQ(b.contact.diameter, a.contact.diameter);
    EXPECT_EQ(b.contact.num_points, a.contact.num_points);
    EXPECT_EQ(b.contact.degenerate, a.contact.degenerate);
  }
  const auto symmetry = [](const ShapeGraph& x) {
    std::vector<std::tuple<int, int, SymmetryKind, double>> out;
    for (const SymmetryEdge& e : x.symmetry) out.emplace_back(e.a, e.b, e.kind, e.error);
    return out;
  };
  EXPECT_EQ(symmetry(r), symmetry(g));
  EXPECT_EQ(r.shape_diagonal, g.shape_diagonal);
  EXPECT_EQ(r.notes, g.notes);
}

TEST(GraphJson, ObbRoundTripIsExact) {
  Obb o;
  o.center = {0.1, -2.0 / 3.0, 1e-17};
  o.axes = partsynth::testing::rotation_z(0.3);
  o.half_extents = {1.0 / 3.0, 0.2, 0.05};
  o.variances = {0.7, 0.2, 0.1};
  expect_same_obb(obb_from_json(nlohmann::json::parse(obb_to_json(o).dump())), o);
}

TEST(GraphJson, MalformedDocumentsAreStoreErrors) {
  const nlohmann::json good = graph_to_json(stool_graph());
  EXPECT_THROW(graph_from_json(nlohmann::json::object()), StoreError);
  EXPECT_THROW(graph_from_json(nlohmann::json::parse("[1, 2]")), StoreError);
  nlohmann::json missing_part = good;
  missing_part["adjacency"][0]["q"] = 99;
  EXPECT_THROW(graph_from_json(missing_part), StoreError);
  nlohmann::json unknown_kind = good;
  unknown_kind["adjacency"][0]["kind"] = "glued";
  EXPECT_THROW(graph_from_json(unknown_kind), StoreError);
}

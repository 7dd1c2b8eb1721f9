// Invariants of the shape graph over every shape of the sample families and the real COSEG chairs.
#include <gtest/gtest.h>
#include <Eigen/LU>

#include "partsynth/graph/build_shape_graph.h"
#include "partsynth/sample/generate.h"
#include "real_data.h"

using namespace partsynth;

namespace {

void check_graph_invariants(const Shape& shape, const ShapeGraph& g, bool expect_connected) {
  SCOPED_TRACE(shape.name);
  const double tol = 1e-9 * std::max(g.shape_diagonal, 1.0);
  // Every face in exactly one part (the meshes here have no degenerate faces).
  std::vector<int> seen(shape.num_faces(), 0);
  for (const PartNode& p : g.parts) {
    for (int f : p.faces) {
      seen[f] += 1;
      EXPECT_EQ(shape.labels[f], p.label);
      for (int k = 0; k < 3; ++k)
        ASSERT_TRUE(p.obb.contains(shape.mesh.V.row(shape.mesh.F(f, k)).transpose(), tol));
    }
    const Eigen::Matrix3d& A = p.obb.axes;
    EXPECT_NEAR((A.transpose() * A - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-9);
    EXPECT_NEAR(A.determinant(), 1.0, 1e-9);
  }
  for (int f = 0; f < shape.num_faces(); ++f) ASSERT_EQ(seen[f], 1) << "face " << f;
  // Contacts lie at both parts (within the near-gap allowance) and have unit, orthogonal vectors.
  const double near = 0.02 * g.shape_diagonal;
  for (const AdjacencyEdge& e : g.adjacency) {
    EXPECT_LT(g.parts[e.p].label, g.parts[e.q].label);
    EXPECT_TRUE(g.parts[e.p].obb.contains(e.contact.center, near));
    EXPECT_TRUE(g.parts[e.q].obb.contains(e.contact.center, near));
    EXPECT_NEAR(e.contact.vectors.determinant(), 1.0, 1e-9);
    EXPECT_GE(e.contact.diameter, 0.0);
    EXPECT_TRUE(std::isfinite(e.contact.diameter));
  }
  if (expect_connected) {
    EXPECT_TRUE(g.connected());
  }
}

}  // namespace

TEST(GraphInvariants, EverySampleFamily) {
  for (sample::Family family : sample::all_families()) {
    sample::SampleOptions opt;
    opt.count = 16;
    opt.seed = 11;
    Collection c = sample::generate_collection(family, opt);
    for (const Shape& s : c.shapes) check_graph_invariants(s, build_shape_graph(s), true);
  }
}

TEST(GraphInvariants, FourLegsOfSampleChairsAreSymmetric) {
  sample::SampleOptions opt;
  opt.count = 40;
  opt.seed = 3;
  Collection c = sample::generate_collection(sample::Family::chairs, opt);
  const int legs = *c.labels.find("legs");
  int checked = 0;
  for (size_t i = 0; i < c.shapes.size(); ++i) {
    if (sample::design_parameters(sample::Family::chairs, opt.seed,
                                  static_cast<int>(i))["leg_count"] != 4)
      continue;
    ShapeGraph g = build_shape_graph(c.shapes[i]);
    std::vector<int> leg_parts;
    for (size_t p = 0; p < g.parts.size(); ++p)
      if (g.parts[p].label == legs) leg_parts.push_back(static_cast<int>(p));
    ASSERT_EQ(leg_parts.size(), 4u) << c.shapes[i].name;
    EXPECT_EQ(g.symmetric_group(leg_parts[0]), leg_parts) << c.shapes[i].name;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(GraphInvariants, RealCosegChairsHaveConnectedGraphs) {
  PARTSYNTH_REQUIRE_DATASET(partsynth::testing::coseg_chairs_dir());
  const Collection c = partsynth::testing::coseg_chairs();
  ASSERT_EQ(c.shapes.size(), 23u);
  for (const Shape& s : c.shapes) {
    ShapeGraph g = build_shape_graph(s);
    check_graph_invariants(s, g, true);
    // Single connected surfaces: parts meet along shared mesh edges.
    for (const AdjacencyEdge& e : g.adjacency) EXPECT_EQ(e.kind, AdjacencyKind::shared_edges);
  }
}

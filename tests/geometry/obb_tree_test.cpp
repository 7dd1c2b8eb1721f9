#include "partsynth/geometry/obb_tree.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "geometry_test_meshes.h"
#include "partsynth/core/error.h"
#include "partsynth/geometry/point_triangle_distance.h"

using namespace partsynth;
using partsynth::testing::uv_sphere;

namespace {
Eigen::Vector3d vtx(const Mesh& m, int f, int k) { return m.V.row(m.F(f, k)).transpose(); }

std::set<std::pair<int, int>> brute_force_intersections(const Mesh& a, const Mesh& b) {
  std::set<std::pair<int, int>> out;
  for (int fa = 0; fa < a.num_faces(); ++fa)
    for (int fb = 0; fb < b.num_faces(); ++fb)
      if (tri_tri_intersection(vtx(a, fa, 0), vtx(a, fa, 1), vtx(a, fa, 2), vtx(b, fb, 0),
                               vtx(b, fb, 1), vtx(b, fb, 2))
              .intersect)
        out.emplace(fa, fb);
  return out;
}
}  // namespace

TEST(ObbTree, SphereTreeInvariants) {
  const Mesh m = uv_sphere(1.0, 64, 32);  // 3968 faces
  const int n = m.num_faces();
  const ObbTree t = ObbTree::build(m.V, m.F);
  ASSERT_EQ(t.num_faces(), n);
  EXPECT_EQ(t.num_nodes(), 2 * n - 1);
  // Every face in exactly one leaf.
  std::vector<int> leaf_faces;
  for (int i = 0; i < t.num_nodes(); ++i) {
    const ObbTreeNode& nd = t.node(i);
    if (nd.is_leaf()) {
      EXPECT_EQ(nd.num_faces(), 1);
      leaf_faces.push_back(t.leaf_face(i));
    } else {
      // Children partition the parent's range.
      EXPECT_EQ(nd.right, nd.left + 1);
      EXPECT_EQ(t.node(nd.left).begin, nd.begin);
      EXPECT_EQ(t.node(nd.left).end, t.node(nd.right).begin);
      EXPECT_EQ(t.node(nd.right).end, nd.end);
      EXPECT_GT(t.node(nd.left).num_faces(), 0);
      EXPECT_GT(t.node(nd.right).num_faces(), 0);
    }
    // The node's box contains its faces' vertices.
    for (int p = nd.begin; p < nd.end; ++p) {
      const int f = t.face_order()[static_cast<size_t>(p)];
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(nd.box.contains(vtx(m, f, k), 1e-12)) << "node " << i;
    }
  }
  std::sort(leaf_faces.begin(), leaf_faces.end());
  ASSERT_EQ(static_cast<int>(leaf_faces.size()), n);
  for (int f = 0; f < n; ++f) EXPECT_EQ(leaf_faces[static_cast<size_t>(f)], f);
  // Midpoint splits on a sphere stay close to balanced: log2(3968) ≈ 12 (measured: 14).
  EXPECT_GE(t.depth(), 12);
  EXPECT_LE(t.depth(), 16);
  // The root is the OBB of all faces.
  const Obb whole = obb_from_faces(m.V, m.F, t.face_order());
  EXPECT_NEAR((t.node(0).box.center - whole.center).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t.node(0).box.half_extents - whole.half_extents).norm(), 0.0, 1e-12);
}

TEST(ObbTree, SplitsAtTheMiddleOfTheLongestAxisByCentroid) {
  // Four small triangles along x at x = 0, 1, 10, 11: the root box spans x in [0, 11.1], so the
  // midpoint split puts faces {0, 1} left and {2, 3} right.
  Eigen::MatrixXd V(12, 3);
  Eigen::MatrixXi F(4, 3);
  const double xs[4] = {0, 1, 10, 11};
  for (int f = 0; f < 4; ++f) {
    V.row(3 * f) << xs[f], 0, 0;
    V.row(3 * f + 1) << xs[f] + 0.1, 0, 0;
    V.row(3 * f + 2) << xs[f], 0.1 * (f + 1), 0.05 * f;
    F.row(f) << 3 * f, 3 * f + 1, 3 * f + 2;
  }
  const ObbTree t = ObbTree::build(V, F, {3, 0, 2, 1});
  const ObbTreeNode& root = t.node(0);
  ASSERT_FALSE(root.is_leaf());
  std::vector<int> left(t.face_order().begin() + t.node(root.left).begin,
                        t.face_order().begin() + t.node(root.left).end);
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<int>{0, 1}));
  EXPECT_EQ(t.depth(), 2);

  // On a sphere: wherever the midpoint plane of the node's longest axis has centroids on both
  // sides, the left child holds exactly those before the plane.
  const Mesh m = uv_sphere(1.0, 24, 12);
  const ObbTree s = ObbTree::build(m.V, m.F);
  const Eigen::MatrixXd C = [&] {
    Eigen::MatrixXd c(m.num_faces(), 3);
    for (int f = 0; f < m.num_faces(); ++f)
      c.row(f) = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3.0;
    return c;
  }();
  int midpoint_splits = 0;
  for (const ObbTreeNode& nd : s.nodes()) {
    if (nd.is_leaf()) continue;
    const Eigen::Vector3d axis = nd.box.axes.col(nd.box.longest_axis());
    auto offset = [&](int p) {
      const int f = s.face_order()[static_cast<size_t>(p)];
      return axis.dot(C.row(f).transpose() - nd.box.center);
    };
    int n_before = 0;
    for (int p = nd.begin; p < nd.end; ++p) n_before += offset(p) < 0;
    if (n_before == 0 || n_before == nd.num_faces()) continue;  // median fallback
    ++midpoint_splits;
    for (int p = nd.begin; p < nd.end; ++p) {
      if (std::abs(offset(p)) > 1e-12) {  // centroids on the plane may round either way
        EXPECT_EQ(offset(p) < 0, p < s.node(nd.left).end);
      }
    }
  }
  EXPECT_GT(midpoint_splits, m.num_faces() / 2);
}

TEST(ObbTree, RootIsThePcaObbOfTheDistinctVertices) {
  // A rotated ellipsoid (distinct eigenvalues). Its poles are shared by many faces: weighting
  // vertices by face count would move the PCA.
  Mesh m = uv_sphere(1.0, 40, 20);
  m.V = (m.V * Eigen::Vector3d(1, 2, 3).asDiagonal() *
         partsynth::testing::generic_rotation().transpose())
            .rowwise() +
        Eigen::RowVector3d(4, -1, 2);
  const ObbTree t = ObbTree::build(m.V, m.F);
  const Obb want = obb_from_points(m.V);  // every vertex is used once
  const Obb& got = t.node(0).box;
  EXPECT_NEAR((got.variances - want.variances).norm(), 0.0, 1e-12);
  EXPECT_NEAR((got.axes - want.axes).norm(), 0.0, 1e-9);
  EXPECT_NEAR((got.center - want.center).norm(), 0.0, 1e-9);
  EXPECT_NEAR((got.half_extents - want.half_extents).norm(), 0.0, 1e-9);
}

TEST(ObbTree, SubsetAndRepeatedFaces) {
  const Mesh m = uv_sphere(1.0, 8, 4);
  const ObbTree t = ObbTree::build(m.V, m.F, {5, 3, 9});
  EXPECT_EQ(t.num_nodes(), 5);
  std::vector<int> order = t.face_order();
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, (std::vector<int>{3, 5, 9}));
  // Four copies of one face: all centroids coincide, so the split falls back to the median.
  const ObbTree d = ObbTree::build(m.V, m.F, {2, 2, 2, 2});
  EXPECT_EQ(d.num_nodes(), 7);
  EXPECT_EQ(d.depth(), 2);
  const ObbTree one = ObbTree::build(m.V, m.F, {0});
  EXPECT_EQ(one.num_nodes(), 1);
  EXPECT_EQ(one.depth(), 0);
  EXPECT_TRUE(one.node(0).is_leaf());
}

TEST(ObbTree, EmptyTreeIntersectsNothing) {
  const Mesh m = uv_sphere(1.0, 8, 4);
  const ObbTree e = ObbTree::build(m.V, m.F, {});
  const ObbTree t = ObbTree::build(m.V, m.F);
  EXPECT_TRUE(e.empty());
  EXPECT_EQ(e.depth(), -1);
  int calls = 0;
  for_each_overlapping_leaf_pair(e, t, 0.0, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(trees_intersect(e, t, m.V, m.F, m.V, m.F));
}

TEST(ObbTree, RejectsBadInput) {
  const Mesh m = uv_sphere(1.0, 8, 4);
  EXPECT_THROW(ObbTree::build(m.V, m.F, {m.num_faces()}), PreconditionError);
  EXPECT_THROW(ObbTree::build(m.V, m.F, {-1}), PreconditionError);
  Eigen::MatrixXi F = m.F;
  F(0, 0) = m.num_vertices();
  EXPECT_THROW(ObbTree::build(m.V, F), PreconditionError);
  Eigen::MatrixXd V = m.V;
  V(0, 0) = std::nan("");
  EXPECT_THROW(ObbTree::build(V, m.F), PreconditionError);
  const ObbTree t = ObbTree::build(m.V, m.F);
  const Mesh other = uv_sphere(1.0, 10, 4);
  EXPECT_THROW(trees_intersect(t, t, other.V, other.F, m.V, m.F), PreconditionError);
  EXPECT_THROW(for_each_overlapping_leaf_pair(t, t, -0.1, [](int, int) {}), PreconditionError);
}

TEST(ObbTree, InterpenetratingVersusSeparatedSpheres) {
  const Mesh a = uv_sphere(1.0, 32, 16);
  const Mesh b = uv_sphere(1.0, 32, 16, Eigen::Vector3d(1.5, 0.1, 0));
  const Mesh c = uv_sphere(1.0, 32, 16, Eigen::Vector3d(2.5, 0, 0));
  const Mesh inner = uv_sphere(0.5, 32, 16, Eigen::Vector3d(0.1, 0, 0));
  const ObbTree ta = ObbTree::build(a.V, a.F), tb = ObbTree::build(b.V, b.F),
                tc = ObbTree::build(c.V, c.F), ti = ObbTree::build(inner.V, inner.F);
  EXPECT_TRUE(trees_intersect(ta, tb, a.V, a.F, b.V, b.F));
  EXPECT_TRUE(trees_intersect(tb, ta, b.V, b.F, a.V, a.F));
  EXPECT_FALSE(trees_intersect(ta, tc, a.V, a.F, c.V, c.F));
  EXPECT_FALSE(trees_intersect(ta, ti, a.V, a.F, inner.V, inner.F));  // surfaces do not meet
}

TEST(ObbTree, IntersectingPairsMatchBruteForce) {
  const Mesh a = uv_sphere(1.0, 16, 8);
  const Mesh b = uv_sphere(0.8, 12, 8, Eigen::Vector3d(1.2, 0.3, 0.2));
  const ObbTree ta = ObbTree::build(a.V, a.F), tb = ObbTree::build(b.V, b.F);
  const auto want = brute_force_intersections(a, b);
  ASSERT_GT(want.size(), 10u);
  std::set<std::pair<int, int>> got;
  for_each_intersecting_face_pair(ta, tb, a.V, a.F, b.V, b.F,
                                  [&](int fa, int fb, const TriTriResult& hit) {
                                    EXPECT_TRUE(hit.intersect);
                                    EXPECT_TRUE(got.emplace(fa, fb).second) << "reported twice";
                                  });
  EXPECT_EQ(got, want);
  // Every intersecting pair is also an overlapping leaf pair, whatever the margin.
  std::set<std::pair<int, int>> leaves;
  for_each_overlapping_leaf_pair(ta, tb, 0.0, [&](int fa, int fb) { leaves.emplace(fa, fb); });
  for (const auto& p : want) EXPECT_TRUE(leaves.count(p));
  EXPECT_LT(leaves.size(), static_cast<size_t>(a.num_faces() * b.num_faces()) / 10);
}

TEST(ObbTree, MarginReportsEveryPairWithinTwiceTheMargin) {
  const Mesh a = uv_sphere(1.0, 12, 6);
  const Mesh b = uv_sphere(1.0, 12, 6, Eigen::Vector3d(2.05, 0, 0));
  const ObbTree ta = ObbTree::build(a.V, a.F), tb = ObbTree::build(b.V, b.F);
  const double margin = 0.1;
  std::set<std::pair<int, int>> leaves;
  for_each_overlapping_leaf_pair(ta, tb, margin, [&](int fa, int fb) { leaves.emplace(fa, fb); });
  int near = 0;
  for (int fa = 0; fa < a.num_faces(); ++fa)
    for (int fb = 0; fb < b.num_faces(); ++fb)
      if (min_distance_between_triangles(vtx(a, fa, 0), vtx(a, fa, 1), vtx(a, fa, 2), vtx(b, fb, 0),
                                         vtx(b, fb, 1), vtx(b, fb, 2)) <= 2 * margin) {
        ++near;
        EXPECT_TRUE(leaves.count({fa, fb})) << fa << " " << fb;
      }
  EXPECT_GT(near, 0);
}

TEST(ObbTree, WithinDistanceFindsTheGap) {
  // (1,0,0) and (-1,0,0)+c are vertices of the two spheres: the gap between the meshes is 0.1.
  const Mesh a = uv_sphere(1.0, 32, 16);
  const Mesh b = uv_sphere(1.0, 32, 16, Eigen::Vector3d(2.1, 0, 0));
  const ObbTree ta = ObbTree::build(a.V, a.F), tb = ObbTree::build(b.V, b.F);
  EXPECT_FALSE(trees_intersect(ta, tb, a.V, a.F, b.V, b.F));
  EXPECT_TRUE(trees_within_distance(ta, tb, a.V, a.F, b.V, b.F, 0.1 + 1e-9));
  EXPECT_FALSE(trees_within_distance(ta, tb, a.V, a.F, b.V, b.F, 0.099));
  EXPECT_THROW(trees_within_distance(ta, tb, a.V, a.F, b.V, b.F, -1.0), PreconditionError);
}

// The surface gap of the exchange quality report: exact against brute force.
#include "partsynth/synth/surface_gap.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "partsynth/geometry/point_triangle_distance.h"
#include "test_meshes.h"

namespace partsynth {
namespace {

struct TwoParts {
  Shape shape;
  std::vector<int> verts_a, faces_b;
};

TwoParts stacked(double gap) {
  TwoParts t;
  testing::append_part(t.shape, testing::box_mesh({0, 0, 0}, {1, 0.1, 1}), 0);  // faces 0..11
  testing::append_part(t.shape, testing::box_mesh({0, 0.1 + gap + 0.5, 0}, {0.2, 0.5, 0.2}),
                       1);  // 12..23
  for (int v = 8; v < 16; ++v) t.verts_a.push_back(v);
  for (int f = 0; f < 12; ++f) t.faces_b.push_back(f);
  return t;
}

TEST(SurfaceGap, BoxesAtAKnownDistance) {
  for (double gap : {0.0, 0.05, 0.3}) {
    const TwoParts t = stacked(gap);
    EXPECT_NEAR(surface_gap(t.shape.mesh, t.verts_a, t.faces_b, Eigen::Vector3d(0, 0.1, 0), 1.0),
                gap, 1e-12);
  }
}

TEST(SurfaceGap, NothingNearGivesTheDistanceToTheNearestVertex) {
  const TwoParts t = stacked(0.05);
  const double d = surface_gap(t.shape.mesh, t.verts_a, t.faces_b, Eigen::Vector3d(5, 0, 0), 0.01);
  EXPECT_NEAR(d, (Eigen::Vector3d(5, 0, 0) - Eigen::Vector3d(0.2, 0.15, 0.2)).norm(), 1e-12);
  EXPECT_EQ(surface_gap(t.shape.mesh, {}, t.faces_b, Eigen::Vector3d::Zero(), 1.0),
            std::numeric_limits<double>::infinity());
}

TEST(SurfaceGap, EqualsBruteForceOnRandomTriangles) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  Mesh m;
  const int nv = 600, nf = 150;
  m.V.resize(nv, 3);
  for (int i = 0; i < nv; ++i) m.V.row(i) << u(rng), u(rng), u(rng);
  m.F.resize(nf, 3);
  for (int f = 0; f < nf; ++f) m.F.row(f) << 3 * f, 3 * f + 1, 3 * f + 2;  // vertices 0..449
  std::vector<int> faces(nf), verts;
  for (int f = 0; f < nf; ++f) faces[f] = f;
  for (int v = 450; v < nv; ++v) verts.push_back(v);
  const Eigen::Vector3d c(0.1, 0.2, -0.1);
  const double radius = 0.8;
  double brute = std::numeric_limits<double>::infinity();
  for (int v : verts) {
    if ((m.V.row(v).transpose() - c).norm() > radius) continue;
    for (int f : faces)
      brute = std::min(brute, std::sqrt(point_triangle_squared_distance(
                                  m.V.row(v).transpose(), m.V.row(m.F(f, 0)).transpose(),
                                  m.V.row(m.F(f, 1)).transpose(), m.V.row(m.F(f, 2)).transpose())));
  }
  // All faces come within 2·radius of c here except far ones; the brute force above uses all
  // faces, so compare with a radius that admits every face.
  EXPECT_NEAR(surface_gap(m, verts, faces, c, radius), brute, 1e-12);
}

}  // namespace
}  // namespace partsynth

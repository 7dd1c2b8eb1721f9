#include "partsynth/sample/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "partsynth/core/error.h"
#include "partsynth/sample/rng.h"
#include "sample_checks.h"

using namespace partsynth;
using namespace partsynth::sample;
using namespace partsynth::sample::testing;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kPi = std::numbers::pi;

/// Closed, consistently oriented, non-degenerate and outward (positive volume).
void expect_valid_shell(const Mesh& m, const char* what) {
  EXPECT_TRUE(closed_and_oriented(m)) << what;
  EXPECT_GT(min_face_area(m), 1e-10) << what;
  EXPECT_GT(volume(m), 0) << what;
}

/// Volume of a regular-polygon prism inscribed in a circle of radius r.
double polygon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2 * kPi / n); }
}  // namespace

TEST(Loft, ClosesRingsWithFansAndPolesAndOrientsOutward) {
  // A square prism whose rings run clockwise seen from +y: loft must still orient it outward.
  Ring a{{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}}, b = a;
  for (auto& p : b) p.y() = 2;
  const Mesh prism = loft({a, b});
  expect_valid_shell(prism, "prism");
  EXPECT_NEAR(volume(prism), 2.0, 1e-12);
  EXPECT_EQ(prism.num_faces(), 4 * 2 + 2 * 4);
  // Pole - ring - pole: an octahedron-like bipyramid.
  Ring mid{{1, 0, 0}, {0, 0, 1}, {-1, 0, 0}, {0, 0, -1}};
  const Mesh bipyramid = loft({{Vector3d(0, -1, 0)}, mid, {Vector3d(0, 1, 0)}});
  expect_valid_shell(bipyramid, "bipyramid");
  EXPECT_NEAR(volume(bipyramid), 4.0 / 3.0, 1e-12);
}

TEST(Loft, RejectsMalformedInput) {
  Ring tri{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}, quad{{0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}};
  EXPECT_THROW(loft({tri}), PreconditionError);
  EXPECT_THROW(loft({tri, quad}), PreconditionError);
  EXPECT_THROW(loft({{Vector3d::Zero()}, {Vector3d::UnitY()}}), PreconditionError);
  EXPECT_THROW(lathe({Vector2d(1, 0), Vector2d(0, 1), Vector2d(1, 2)}, 8), PreconditionError);
}

TEST(Primitives, FrustumAndLatheHaveTheExpectedVolume) {
  const int n = 24;
  const Mesh cyl = frustum(0.5, 0.5, 2.0, n);
  expect_valid_shell(cyl, "cylinder");
  EXPECT_NEAR(volume(cyl), polygon_area(0.5, n) * 2.0, 1e-9);
  // A cone (pole at the top) has a third of the prism volume.
  const Mesh cone = lathe({Vector2d(0.5, 0), Vector2d(0, 1)}, n);
  expect_valid_shell(cone, "cone");
  EXPECT_NEAR(volume(cone), polygon_area(0.5, n) / 3.0, 1e-9);
  // A star-modulated lathe stays closed and outward.
  const Mesh star =
      lathe({Vector2d(1, 0), Vector2d(1, 0.1), Vector2d(0.2, 0.3)}, 25,
            [](double phi, int ring) { return ring < 2 ? 0.5 + 0.4 * std::cos(5 * phi) : 1.0; });
  expect_valid_shell(star, "star lathe");
}

TEST(Primitives, RoundedBoxApproachesTheBoxVolume) {
  const Vector3d half(0.4, 0.1, 0.3);
  for (bool bevel_bottom : {true, false}) {
    const Mesh box = rounded_box(half, 0.02, 0.01, 24, 3, bevel_bottom);
    expect_valid_shell(box, "rounded box");
    const double full = 8 * half.prod();
    EXPECT_LT(volume(box), full);
    EXPECT_GT(volume(box), 0.97 * full);
    const Vector3d lo = box.V.colwise().minCoeff(), hi = box.V.colwise().maxCoeff();
    EXPECT_TRUE(lo.isApprox(-half, 1e-12)) << lo.transpose();
    EXPECT_TRUE(hi.isApprox(half, 1e-12)) << hi.transpose();
  }
  // Radii larger than the box are clamped, not turned into a broken shell.
  expect_valid_shell(rounded_box(Vector3d(0.1, 0.05, 0.1), 5.0, 5.0, 16), "clamped box");
}

TEST(Primitives, EllipsoidSuperellipsoidTubeTorusAndAirfoil) {
  const Mesh e = ellipsoid(Vector3d(0.3, 0.5, 0.2), 48);
  expect_valid_shell(e, "ellipsoid");
  EXPECT_NEAR(volume(e), 4.0 / 3.0 * kPi * 0.3 * 0.5 * 0.2, 0.03 * volume(e));
  const Mesh s = superellipsoid(Vector3d(0.3, 0.1, 0.3), 0.3, 1.0, 24);
  expect_valid_shell(s, "superellipsoid");
  EXPECT_GT(volume(s), volume(ellipsoid(Vector3d(0.3, 0.1, 0.3), 24)));  // boxier

  // A straight tube is a cylinder of the path's length.
  const Mesh t = tube({Vector3d(0, 0, 0), Vector3d(0, 0.5, 0), Vector3d(0, 1, 0)}, 0.1, 16);
  expect_valid_shell(t, "tube");
  EXPECT_NEAR(volume(t), polygon_area(0.1, 16) * 1.0, 1e-9);
  // A bent tube (Bézier) and a torus arc stay valid.
  expect_valid_shell(tube(bezier(Vector3d(0, 0, 0), Vector3d(0.3, 0, 0), Vector3d(0.3, 0.4, 0),
                                 Vector3d(0, 0.4, 0), 16),
                          0.03, 12),
                     "bezier tube");
  const Mesh ta =
      torus_arc(Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY(), 0.2, 0.02, -1.5, 1.5, 24);
  expect_valid_shell(ta, "torus arc");
  EXPECT_NEAR(volume(ta), kPi * 0.02 * 0.02 * 0.2 * 3.0, 0.08 * volume(ta));  // Pappus

  const Ring foil =
      airfoil_ring(Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY(), 1.0, 0.12, 12);
  ASSERT_EQ(foil.size(), 24u);
  double max_t = 0;
  for (const auto& p : foil) max_t = std::max(max_t, p.y());
  EXPECT_NEAR(max_t, 0.06, 0.002);  // NACA 0012: 12% thick
  Ring tip = airfoil_ring(Vector3d(0.2, 0, 1), Vector3d::UnitX(), Vector3d::UnitY(), 0.5, 0.12, 12);
  expect_valid_shell(loft({foil, tip}), "wing");
}

TEST(Primitives, MirroringKeepsShellsOutward) {
  const Mesh cone = lathe({Vector2d(0.5, 0), Vector2d(0.2, 1)}, 12);
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.linear() = Vector3d(-1, 1, 1).asDiagonal();
  const Mesh mirrored = transformed(cone, m);
  expect_valid_shell(mirrored, "mirrored");
  EXPECT_NEAR(volume(mirrored), volume(cone), 1e-12);
  const Mesh cat = concatenate({cone, mirrored});
  EXPECT_EQ(cat.num_faces(), 2 * cone.num_faces());
  EXPECT_TRUE(closed_and_oriented(cat));
}

TEST(Rng, IsDeterministicAndWellBehaved) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differs |= x != c.next();
  }
  EXPECT_TRUE(differs);
  // SplitMix64's published first output for seed 0.
  EXPECT_EQ(Rng(0).next(), 0xE220A8397B1DCDAFull);
  Rng r(7);
  std::set<int> seen;
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 30000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const int k = r.integer(-2, 2);
    ASSERT_GE(k, -2);
    ASSERT_LE(k, 2);
    seen.insert(k);
    ++counts[r.pick({0.2, 0.5, 0.3})];
  }
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_NEAR(counts[0] / 30000.0, 0.2, 0.015);
  EXPECT_NEAR(counts[1] / 30000.0, 0.5, 0.015);
  EXPECT_NEAR(counts[2] / 30000.0, 0.3, 0.015);
  // Independent per-shape streams.
  EXPECT_NE(shape_rng(1, 2, 3).next(), shape_rng(1, 2, 4).next());
  EXPECT_NE(shape_rng(1, 2, 3).next(), shape_rng(2, 2, 3).next());
  EXPECT_EQ(shape_rng(1, 2, 3).next(), shape_rng(1, 2, 3).next());
}

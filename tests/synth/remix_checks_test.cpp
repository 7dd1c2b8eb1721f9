// The remix's checks on tiny meshes built in code (exact values), its shape distance, PNG writer,
// thumbnails and target sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../explore/explore_fixtures.h"
#include "partsynth/explore/session_parts.h"
#include "partsynth/synth/remix/check_contacts.h"
#include "partsynth/synth/remix/check_interpenetration.h"
#include "partsynth/synth/remix/check_relations.h"
#include "partsynth/synth/remix/check_standing.h"
#include "partsynth/synth/remix/png_image.h"
#include "partsynth/synth/remix/shape_distance.h"
#include "partsynth/synth/remix/target_sampling.h"
#include "partsynth/synth/remix/thumbnail.h"

namespace partsynth {
namespace remix_checks_test {

/// An axis-aligned box [lo, hi] as 12 outward triangles, appended to `m`; returns its face ids.
std::vector<int> add_box(Mesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const int v0 = m.num_vertices(), f0 = m.num_faces();
  m.V.conservativeResize(v0 + 8, 3);
  for (int k = 0; k < 8; ++k)
    m.V.row(v0 + k) << (k & 1 ? hi.x() : lo.x()), (k & 2 ? hi.y() : lo.y()),
        (k & 4 ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  m.F.conservativeResize(f0 + 12, 3);
  std::vector<int> faces;
  for (int q = 0; q < 6; ++q) {
    const int* c = quads[q];
    m.F.row(f0 + 2 * q) << v0 + c[0], v0 + c[1], v0 + c[2];
    m.F.row(f0 + 2 * q + 1) << v0 + c[0], v0 + c[2], v0 + c[3];
    faces.push_back(f0 + 2 * q);
    faces.push_back(f0 + 2 * q + 1);
  }
  return faces;
}

PartLayout two_boxes(const Eigen::Vector3d& lo_b, const Eigen::Vector3d& hi_b, bool adjacent) {
  PartLayout L;
  L.part_faces.push_back(add_box(L.mesh, {0, 0, 0}, {1, 1, 1}));
  L.part_faces.push_back(add_box(L.mesh, lo_b, hi_b));
  L.part_labels = {0, 1};
  for (const auto& f : L.part_faces) L.trees.push_back(ObbTree::build(L.mesh.V, L.mesh.F, f));
  if (adjacent) L.adjacency = {{0, 1}};
  L.diagonal = mesh_diagonal(L.mesh);
  return L;
}

TEST(RemixCheckContacts, GapOfSeparatedBoxesIsTheirDistance) {
  const PartLayout apart = two_boxes({0, 1.25, 0}, {1, 2.25, 1}, true);
  EXPECT_NEAR(part_gap(apart, 0, 1), 0.25, 1e-12);
  const CheckResult c = check_contacts(apart, 0.01);
  EXPECT_NEAR(c.value, 0.25 / std::sqrt(1 + 2.25 * 2.25 + 1), 1e-12);
  EXPECT_FALSE(c.pass);
  const PartLayout touching = two_boxes({0.2, 1, 0.2}, {0.8, 2, 0.8}, true);
  EXPECT_EQ(part_gap(touching, 0, 1), 0.0);
  EXPECT_TRUE(check_contacts(touching, 0.01).pass);
}

TEST(RemixCheckInterpenetration, CrossingLengthOfABoxThroughAnother) {
  // B's four sides cross A's top face along a square of side 0.5: length 2.
  const PartLayout through = two_boxes({0.25, 0.5, 0.25}, {0.75, 1.5, 0.75}, false);
  EXPECT_NEAR(intersection_length(through, 0, 1), 2.0, 1e-9);
  const CheckResult c = check_interpenetration(through, 0.0);
  EXPECT_NEAR(c.value, 2.0 / std::sqrt(4.25), 1e-9);
  EXPECT_FALSE(c.pass);
  // Adjacent parts may meet: not counted.
  EXPECT_TRUE(
      check_interpenetration(two_boxes({0.25, 0.5, 0.25}, {0.75, 1.5, 0.75}, true), 0.0).pass);
  EXPECT_EQ(check_interpenetration(two_boxes({0, 1.25, 0}, {1, 2.25, 1}, false), 0.0).value, 0.0);
}

TEST(RemixCheckStanding, TableOnOneCentralLegStandsOnACornerLegTips) {
  Mesh table;
  add_box(table, {0, 0.9, 0}, {1, 1, 1});
  add_box(table, {0.45, 0, 0.45}, {0.55, 0.9, 0.55});
  const Standing s = standing(table, Eigen::Vector3d::UnitY(), 0.005);
  EXPECT_EQ(s.ground_vertices, 4);
  EXPECT_EQ(s.hull_vertices, 4);
  EXPECT_NEAR(s.center_of_mass.x(), 0.5, 1e-12);
  EXPECT_NEAR(s.center_of_mass.z(), 0.5, 1e-12);
  EXPECT_NEAR(s.margin, 0.05 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(check_standing(table, Eigen::Vector3d::UnitY(), 0.005, 0.0, true).pass);
  Mesh tipping;
  add_box(tipping, {0, 0.9, 0}, {1, 1, 1});
  add_box(tipping, {0, 0, 0}, {0.1, 0.9, 0.1});
  const CheckResult c = check_standing(tipping, Eigen::Vector3d::UnitY(), 0.005, 0.0, true);
  EXPECT_LT(c.value, 0.0);
  EXPECT_FALSE(c.pass);
  // The centre of mass lies on the diagonal x = z; its distance to the corner (0.1, 0.1).
  const Standing t = standing(tipping, Eigen::Vector3d::UnitY(), 0.005);
  EXPECT_NEAR(t.margin, -std::sqrt(2.0) * (t.center_of_mass.x() - 0.1) / std::sqrt(3.0), 1e-12);
  EXPECT_FALSE(check_standing(tipping, Eigen::Vector3d::UnitY(), 0.005, 0.0, true).pass);
  EXPECT_TRUE(check_standing(tipping, Eigen::Vector3d::UnitY(), 0.005, 0.0, false).pass);
}

TEST(RemixCheckRelations, MahalanobisUnderTheCovarianceWithItsFloor) {
  Relation r;
  r.mean = Eigen::Vector4d(1, 0, 0, 0);
  r.covariance = Eigen::Vector4d(1, 4, 0, 0).asDiagonal();
  const double f = k_mahalanobis_floor;
  EXPECT_NEAR(relation_mahalanobis(r, {2, 2, 0, 0}), std::sqrt(1 / (1 + f) + 4 / (4 + f)), 1e-12);
  EXPECT_NEAR(relation_mahalanobis(r, {1, 0, 0, 0.01}), 0.01 / std::sqrt(f), 1e-12);
}

TEST(RemixShapeDistance, ZeroForTheSameSurfaceSymmetricOtherwise) {
  Mesh a, b;
  add_box(a, {0, 0, 0}, {1, 1, 1});
  add_box(b, {0, 0, 0}, {1, 2, 1});
  const Eigen::MatrixXd P = surface_samples(a, 100);
  ASSERT_EQ(P.rows(), 100);
  for (Eigen::Index i = 0; i < P.rows(); ++i) {  // every sample on the box's surface
    const Eigen::Vector3d p = P.row(i).transpose();
    EXPECT_NEAR(std::min((p.array()).abs().minCoeff(), (1 - p.array()).abs().minCoeff()), 0.0,
                1e-12);
  }
  EXPECT_EQ(surface_samples(a, 100), P);  // deterministic
  const SampledShape sa = sample_shape(a, 128), sb = sample_shape(b, 128);
  EXPECT_EQ(shape_distance(sa, sample_shape(a, 128)), 0.0);
  EXPECT_GT(shape_distance(sa, sb), 0.01);
  EXPECT_EQ(shape_distance(sa, sb), shape_distance(sb, sa));
  // A bound below the distance stops early with some value at or above the bound; above it the
  // distance is exact.
  const double d = shape_distance(sa, sb);
  EXPECT_GE(shape_distance(sa, sb, d / 4), d / 4);
  EXPECT_LT(shape_distance(sa, sb, d / 4), d);
  EXPECT_EQ(shape_distance(sa, sb, 2 * d), d);
}

TEST(RemixPng, StoredDeflateLayoutAndCrcs) {
  RgbImage img(2, 1, 10, 20, 30);
  img.pixels[3] = 200;
  const std::string png = encode_png(img);
  // signature 8 + IHDR 25 + IDAT (12 + zlib 2 + block header 5 + 7 raw bytes + adler 4) + IEND 12
  ASSERT_EQ(png.size(), 8u + 25u + 30u + 12u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n"));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(png.substr(37, 4), "IDAT");
  const std::string raw = png.substr(41 + 7, 7);
  EXPECT_EQ(raw, std::string("\0\x0a\x14\x1e\xc8\x14\x1e", 7));
  // The IEND chunk of every PNG ends in the CRC ae 42 60 82.
  EXPECT_EQ(png.substr(png.size() - 4), std::string("\xae\x42\x60\x82"));
}

TEST(RemixThumbnail, DrawsTheShapeInTheMiddleOnWhite) {
  Mesh box;
  add_box(box, {0, 0, 0}, {1, 1, 1});
  const RgbImage img = render_thumbnail(box, std::vector<Color>(12, Color{1.0f, 0.0f, 0.0f}));
  ASSERT_EQ(img.width, 160);
  auto px = [&](int x, int y) { return &img.pixels[3 * (static_cast<size_t>(y) * 160 + x)]; };
  EXPECT_EQ(px(0, 0)[0], 255);
  EXPECT_EQ(px(0, 0)[1], 255);
  EXPECT_GT(px(80, 80)[0], 60);  // red, shaded
  EXPECT_EQ(px(80, 80)[1], 0);
}

TEST(RemixTargets, DrawnInsideOccupiedCellsOfTheDensity) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 40);
  sample::Rng rng(7);
  int tested = 0;
  for (const Relation& r : ctx->analysis.relations) {
    if (r.num_params < 1) continue;
    ++tested;
    const int bins = 20;
    for (int i = 0; i < 200; ++i) {
      const Eigen::VectorXd y = draw_target(r, rng, bins);
      bool occupied = false;
      for (Eigen::Index e = 0; e < r.scores.rows() && !occupied; ++e) {
        bool same = true;
        for (int p = 0; p < r.num_params; ++p) {
          const double w = (r.score_max[p] - r.score_min[p]) / bins;
          auto cell = [&](double v) {
            return std::clamp(static_cast<int>(std::floor((v - r.score_min[p]) / w)), 0, bins - 1);
          };
          EXPECT_GE(y[p], r.score_min[p]);
          EXPECT_LE(y[p], r.score_max[p]);
          same = same && (!(w > 0) || cell(y[p]) == cell(r.scores(e, p)));
        }
        occupied = same;
      }
      EXPECT_TRUE(occupied) << "a target in an empty cell";
    }
  }
  EXPECT_GT(tested, 0);
}

}  // namespace remix_checks_test
}  // namespace partsynth

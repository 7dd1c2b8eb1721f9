// Preparation steps on tiny meshes built in code, with exact expected numbers.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "partsynth/coanalysis/features/agd.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/features/geodesic_graph.h"
#include "partsynth/coanalysis/preparation/absorb_small_components.h"
#include "partsynth/coanalysis/preparation/degenerate_faces.h"
#include "partsynth/coanalysis/preparation/orient_faces.h"
#include "partsynth/coanalysis/preparation/prepare_shape.h"
#include "partsynth/coanalysis/preparation/set_aside_labels.h"
#include "partsynth/coanalysis/preparation/weld_vertices.h"
#include "partsynth/core/error.h"
#include "partsynth/geometry/mesh_measures.h"
#include "test_meshes.h"

namespace partsynth {
namespace {

/// A unit square as two triangles that share no vertex index (6 vertices, 2 of them repeated).
Mesh soup_square() {
  Mesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0,  // triangle 0
      0, 0, 0, 1, 1, 0, 0, 1, 0;     // triangle 1: copies of corners 0 and 2
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 3, 4, 5;
  return m;
}

/// A strip of n triangles along x in the z = 0 plane, consistently wound (normals +z).
Mesh strip(int n) {
  Mesh m;
  const int cols = n / 2 + 1;
  m.V.resize(2 * (cols + 1), 3);
  for (int i = 0; i <= cols; ++i) {
    m.V.row(2 * i) << i, 0, 0;
    m.V.row(2 * i + 1) << i, 1, 0;
  }
  m.F.resize(n, 3);
  for (int t = 0; t < n; ++t) {
    const int i = t / 2;
    if (t % 2 == 0)
      m.F.row(t) << 2 * i, 2 * i + 2, 2 * i + 1;
    else
      m.F.row(t) << 2 * i + 1, 2 * i + 2, 2 * i + 3;
  }
  return m;
}

Mesh concat(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.V.resize(a.num_vertices() + b.num_vertices(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.num_faces() + b.num_faces(), 3);
  m.F << a.F, (b.F.array() + a.num_vertices()).matrix();
  return m;
}

/// Number of manifold edges traversed in the same direction by both of their faces.
int inconsistent_edges(const Eigen::MatrixXi& F) {
  int bad = 0;
  for (int f = 0; f < F.rows(); ++f)
    for (int g = f + 1; g < F.rows(); ++g)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l)
          if (F(f, k) == F(g, l) && F(f, (k + 1) % 3) == F(g, (l + 1) % 3)) ++bad;
  return bad;
}

TEST(WeldVertices, TwoTrianglesWithDuplicatedVerticesWeldToFour) {
  const Mesh m = soup_square();
  const WeldResult w = weld_vertices(m.V, m.F, 1e-9);
  EXPECT_EQ(w.V.rows(), 4);
  EXPECT_EQ(w.welded, 2);
  EXPECT_EQ(w.vertex_map[3], w.vertex_map[0]);
  EXPECT_EQ(w.vertex_map[4], w.vertex_map[2]);
  // Nothing to weld keeps the order.
  const WeldResult again =
      weld_vertices(w.V, (Eigen::MatrixXi(2, 3) << 0, 1, 2, 0, 2, 3).finished(), 1e-9);
  EXPECT_EQ(again.welded, 0);
  EXPECT_EQ(again.vertex_map, (Eigen::VectorXi(4) << 0, 1, 2, 3).finished());

  const PreparedShape p = prepare_shape(m);
  EXPECT_EQ(p.report.vertices, 6);
  EXPECT_EQ(p.report.vertices_welded, 2);
  EXPECT_EQ(p.mesh.num_vertices(), 4);
  EXPECT_EQ(p.report.components_before, 2);
  EXPECT_EQ(p.report.components_welded, 1);
  EXPECT_EQ(p.report.gaps_bridged, 0);
  EXPECT_NEAR(p.report.weld_tolerance, 1e-5 * std::sqrt(2.0), 1e-15);
}

TEST(WeldVertices, ToleranceIsRelativeToTheShapeSize) {
  Mesh m = soup_square();
  m.V(3, 0) = 5e-6;  // 5e-6 apart on a shape of diagonal √2: welded at 1e-5 × √2
  EXPECT_EQ(prepare_shape(m).report.vertices_welded, 2);
  m.V(3, 0) = 2e-5;  // beyond the tolerance
  EXPECT_EQ(prepare_shape(m).report.vertices_welded, 1);
  Mesh big = soup_square();
  big.V *= 1000.0;
  big.V(3, 0) = 5e-3;  // the same relative offset on a 1000× larger shape
  EXPECT_EQ(prepare_shape(big).report.vertices_welded, 2);
}

TEST(SetAsideFaces, ZeroAreaFaceIsSetAsideAndTakesANeighboursValues) {
  Mesh m = strip(4);
  m.V.conservativeResize(m.num_vertices() + 1, 3);
  m.V.row(m.num_vertices() - 1) << 0.5, 0, 0;  // on the edge between vertices 0 and 2
  m.F.conservativeResize(5, 3);
  m.F.row(4) << 0, 2, m.num_vertices() - 1;  // collinear: zero area
  const SetAsideFaces s = find_set_aside_faces(m.V, m.F);
  EXPECT_EQ(s.degenerate, std::vector<int>{4});
  EXPECT_TRUE(s.duplicate.empty());
  EXPECT_EQ(s.kept.size(), 4u);

  const PreparedShape p = prepare_shape(m);
  EXPECT_EQ(p.report.degenerate_faces, 1);
  EXPECT_EQ(p.mesh.num_faces(), 4);
  EXPECT_EQ(p.working_face.size(), 5);
  const int donor = p.original_face[p.working_face[4]];
  bool shares_vertex = false;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) shares_vertex = shares_vertex || m.F(donor, k) == m.F(4, l);
  EXPECT_TRUE(shares_vertex);
  // A repeated index is degenerate too.
  Mesh r = strip(2);
  r.F.conservativeResize(3, 3);
  r.F.row(2) << 1, 1, 2;
  EXPECT_EQ(prepare_shape(r).report.degenerate_faces, 1);
}

TEST(SetAsideFaces, DuplicateAndDoubleSidedFacesAreSetAsideWithTheirTwin) {
  Mesh m = strip(4);
  m.F.conservativeResize(6, 3);
  m.F.row(4) << m.F(1, 0), m.F(1, 2), m.F(1, 1);  // face 1, reversed (double-sided)
  m.F.row(5) << m.F(3, 1), m.F(3, 2), m.F(3, 0);  // face 3, rotated (a stacked copy)
  const PreparedShape p = prepare_shape(m);
  EXPECT_EQ(p.report.duplicate_faces, 2);
  EXPECT_EQ(p.report.degenerate_faces, 0);
  EXPECT_EQ(p.mesh.num_faces(), 4);
  EXPECT_EQ(p.working_face[4], p.working_face[1]);
  EXPECT_EQ(p.working_face[5], p.working_face[3]);
  EXPECT_EQ(p.report.faces_reoriented, 0);
  // Features land on the stored faces: the duplicates get their twin's row.
  FeatureOptions o;
  o.weights = {{"sdf", 0}, {"sc", 0}};
  const FaceFeatures f = compute_shape_features(m, o);
  ASSERT_EQ(f.num_faces(), 6);
  EXPECT_EQ(f.values.row(4), f.values.row(1));
  EXPECT_EQ(f.values.row(5), f.values.row(3));
  // And their labels after the co-analysis.
  std::vector<int> labels{0, 1, 2, 3, 7, 8};
  EXPECT_EQ(copy_labels_to_set_aside_faces(p, labels), 2);
  EXPECT_EQ(labels, (std::vector<int>{0, 1, 2, 3, 1, 3}));
}

TEST(OrientFaces, FlippedFaceInAStripIsReoriented) {
  Mesh m = strip(6);
  std::swap(m.F(2, 1), m.F(2, 2));
  EXPECT_EQ(inconsistent_edges(m.F), 2);
  const Eigen::MatrixXi flipped = m.F;
  Eigen::MatrixXi F = m.F;
  const OrientResult o = orient_faces(m.V, F);
  EXPECT_EQ(o.faces_flipped, 1);
  EXPECT_EQ(o.patches, 1);
  EXPECT_EQ(o.conflicts, 0);
  EXPECT_EQ(inconsistent_edges(F), 0);
  EXPECT_EQ(F.row(2), strip(6).F.row(2));  // back to the neighbours' winding
  for (int f : {0, 1, 3, 4, 5}) EXPECT_EQ(F.row(f), flipped.row(f));
  EXPECT_EQ(prepare_shape(m).report.faces_reoriented, 1);
  // Even when the wrong face is the first one.
  Mesh first = strip(6);
  std::swap(first.F(0, 1), first.F(0, 2));
  EXPECT_EQ(orient_faces(first.V, first.F).faces_flipped, 1);
  EXPECT_EQ(first.F, strip(6).F);
}

TEST(OrientFaces, ClosedShellsAreTurnedOutward) {
  const Mesh box = testing::box_mesh({0, 0, 0}, {1, 2, 3});
  Eigen::MatrixXi F = box.F;
  EXPECT_EQ(orient_faces(box.V, F).faces_flipped, 0);
  EXPECT_EQ(F, box.F);
  // Inside out as a whole: all 12 faces flipped back.
  Eigen::MatrixXi inside_out = box.F;
  inside_out.col(1).swap(inside_out.col(2));
  const OrientResult o = orient_faces(box.V, inside_out);
  EXPECT_EQ(o.faces_flipped, 12);
  EXPECT_EQ(o.closed_patches, 1);
  EXPECT_EQ(inside_out, box.F);
  // One face of a closed box flipped.
  Eigen::MatrixXi one = box.F;
  std::swap(one(7, 1), one(7, 2));
  EXPECT_EQ(orient_faces(box.V, one).faces_flipped, 1);
  EXPECT_EQ(one, box.F);
}

TEST(AbsorbSmallComponents, ThreeFaceCapNearABigBoxIsAbsorbed) {
  const Mesh box = testing::box_mesh({0, 0, 0}, {1, 1, 1});
  // A 3-face cap (a triangle fan, area 0.015 = 0.06% of the box) just above the top face.
  Mesh cap;
  cap.V.resize(4, 3);
  cap.V << 0, 1.01, 0, 0.1, 1.01, 0, -0.05, 1.01, 0.1, -0.05, 1.01, -0.1;
  cap.F.resize(3, 3);
  cap.F << 0, 1, 2, 0, 2, 3, 0, 3, 1;
  const Mesh m = concat(box, cap);
  const FaceComponents fc = face_components(m.F);
  ASSERT_EQ(fc.count, 2);
  const AbsorbResult a = absorb_small_components(m.V, m.F, fc.component, fc.count, 0.005);
  EXPECT_EQ(a.absorbed, 1);
  EXPECT_EQ(a.parts, 1);
  for (int f = 12; f < 15; ++f) EXPECT_EQ(a.part[f], a.part[0]);
  const PreparedShape p = prepare_shape(m);
  EXPECT_EQ(p.report.components_before, 2);
  EXPECT_EQ(p.report.components_welded, 2);
  EXPECT_EQ(p.report.small_components_absorbed, 1);
  EXPECT_EQ(p.report.components_after, 1);
  // Two boxes of equal size: neither is small.
  const Mesh two = concat(box, testing::box_mesh({3, 0, 0}, {1, 1, 1}));
  EXPECT_EQ(prepare_shape(two).report.small_components_absorbed, 0);
  EXPECT_EQ(prepare_shape(two).report.components_after, 2);
}

TEST(BridgeComponents, TwoCubesApartAreBridgedAndTheAgdIsFiniteEverywhere) {
  const Mesh a = testing::box_mesh({0, 0, 0}, {0.5, 0.5, 0.5});
  const Mesh b = testing::box_mesh({1.0 + 1e-4, 0, 0}, {0.5, 0.5, 0.5});
  const Mesh m = concat(a, b);
  const PreparedShape p = prepare_shape(m);
  EXPECT_EQ(p.report.components_before, 2);
  EXPECT_EQ(p.report.components_after, 2);
  EXPECT_EQ(p.report.vertices_welded, 0);  // 1e-4 is beyond the 1e-5 × diagonal weld
  EXPECT_EQ(p.report.gaps_bridged, 1);
  const double diag = bounding_box_diagonal(m.V);
  EXPECT_NEAR(p.report.largest_gap, 1e-4 / diag, 1e-12);
  const VertexGraph g = mesh_edge_graph(p.mesh.V, p.mesh.F, p.bridges);
  int count = 0;
  graph_components(g, &count);
  EXPECT_EQ(count, 1);
  const Eigen::VectorXd agd = vertex_agd(all_geodesics(p.mesh, g));
  EXPECT_TRUE(agd.allFinite());
  EXPECT_GT(agd.minCoeff(), 0.5);  // every vertex reaches the other cube
  FeatureOptions o;
  o.weights = {{"sdf", 0}};
  const FaceFeatures f = compute_shape_features(m, o);
  EXPECT_TRUE(f.values.allFinite());
  const Eigen::VectorXd agd_faces = f.values.col(f.column("agd"));
  EXPECT_GT(agd_faces.minCoeff(), 0.3);  // normalized by the maximum
}

TEST(PrepareShape, CleanClosedMeshIsUnchanged) {
  const Mesh box = testing::box_mesh({0, 0, 0}, {1, 2, 3});
  const PreparedShape p = prepare_shape(box);
  EXPECT_TRUE(p.report.unchanged());
  EXPECT_EQ(p.mesh.V, box.V);
  EXPECT_EQ(p.mesh.F, box.F);
  EXPECT_EQ(p.report.components_before, 1);
  EXPECT_EQ(p.report.components_after, 1);
  for (int f = 0; f < 12; ++f) EXPECT_EQ(p.working_face[f], f);
}

TEST(PrepareShape, DisabledKeepsTheStoredMeshAndTheKeyChanges) {
  Mesh m = strip(6);
  std::swap(m.F(2, 1), m.F(2, 2));
  PreparationOptions off;
  off.enabled = false;
  const PreparedShape p = prepare_shape(m, off);
  EXPECT_EQ(p.mesh.F, m.F);
  EXPECT_EQ(p.report.faces_reoriented, 0);
  EXPECT_NE(off.key(), PreparationOptions{}.key());
  FeatureOptions a, b;
  b.preparation.weld_relative = 1e-4;
  EXPECT_NE(a.settings_key(), b.settings_key());
  EXPECT_NE(a.settings_key().find("preparation-v1"), std::string::npos);
  PreparationOptions bad;
  bad.weld_relative = -1;
  EXPECT_THROW(prepare_shape(m, bad), PreconditionError);
}

TEST(PrepareShape, EveryFaceDegenerateKeepsTheStoredFaces) {
  Mesh m = soup_square();
  m.V.row(2) << 2, 0, 0;  // face 0 collinear
  m.F = m.F.topRows(1).eval();
  const PreparedShape p = prepare_shape(m);
  EXPECT_EQ(p.mesh.num_faces(), 1);
  EXPECT_EQ(p.working_face[0], 0);
  EXPECT_EQ(p.report.degenerate_faces, 0);
}

TEST(PreparationReport, EncodesAndDecodes) {
  PreparationReport r;
  r.faces = 10, r.vertices = 8, r.weld_tolerance = 1.5e-5, r.vertices_welded = 3;
  r.degenerate_faces = 1, r.duplicate_faces = 2, r.components_before = 7, r.components_welded = 4;
  r.components_after = 3, r.small_components_absorbed = 1, r.gaps_bridged = 2;
  r.largest_gap = 0.01, r.faces_reoriented = 5, r.orientation_conflicts = 0;
  const auto back = decode_preparation_report(encode_preparation_report(r));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, r);
  EXPECT_FALSE(decode_preparation_report("prep1;faces=1;"));
  EXPECT_FALSE(decode_preparation_report("garbage"));
  std::string bad = encode_preparation_report(r);
  bad.replace(bad.find("faces=10"), 8, "faces=-1");
  EXPECT_FALSE(decode_preparation_report(bad));
  EXPECT_NE(describe(r).find("3 vertices welded"), std::string::npos);
}

TEST(PrepareShape, HundredThousandFaceSoupWeldsIntoOneShell) {
  // A soup: 100k faces of a subdivided sphere-like grid, every face with its own vertices.
  const int n = 224;  // 2·n·n ≈ 100k faces
  Mesh m;
  m.V.resize(6 * n * n, 3);
  m.F.resize(2 * n * n, 3);
  int v = 0, f = 0;
  auto at = [&](int i, int j) {
    const double u = 2 * M_PI * i / n, w = M_PI * (0.02 + 0.96 * j / n);
    return Eigen::RowVector3d(std::sin(w) * std::cos(u), std::cos(w), std::sin(w) * std::sin(u));
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Eigen::RowVector3d p00 = at(i, j), p10 = at(i + 1, j), p01 = at(i, j + 1),
                               p11 = at(i + 1, j + 1);
      m.V.row(v) = p00, m.V.row(v + 1) = p10, m.V.row(v + 2) = p11;
      m.F.row(f++) << v, v + 1, v + 2;
      m.V.row(v + 3) = p00, m.V.row(v + 4) = p11, m.V.row(v + 5) = p01;
      m.F.row(f++) << v + 3, v + 4, v + 5;
      v += 6;
    }
  const auto t0 = std::chrono::steady_clock::now();
  const PreparedShape p = prepare_shape(m);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(p.report.faces, 2 * n * n);
  EXPECT_EQ(p.report.components_before, 2 * n * n);
  EXPECT_LE(p.report.components_after, 2);
  EXPECT_GT(p.report.vertices_welded, 5 * n * n - 2 * n);
  // The time is recorded, not asserted (no timed tests: the sanitizer build took 6.5 s on the
  // loaded machine); measured ≈ 0.1–0.3 s in Release (docs/PREPARATION.md).
  RecordProperty("prepare_seconds", std::to_string(s));
}

}  // namespace
}  // namespace partsynth

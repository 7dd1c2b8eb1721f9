// Every feature is defined and finite on awkward meshes (issue 6 item 9).
#include <cmath>

#include <gtest/gtest.h>

#include "feature_meshes.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/core/error.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;

void expect_finite(const Mesh& m, const char* what) {
  FeatureOptions o;
  const FaceFeatures f = compute_shape_features(m, o);
  EXPECT_EQ(f.num_faces(), m.num_faces()) << what;
  EXPECT_EQ(f.num_features(), 7) << what;
  EXPECT_TRUE(f.values.allFinite()) << what;
  EXPECT_TRUE(f.sc_histograms.allFinite()) << what;
  Shape s;
  s.name = what;
  s.mesh = m;
  const auto all = compute_collection_features({s}, o);
  EXPECT_TRUE(all[0].values.allFinite()) << what;
  const int sc = all[0].column("sc");
  for (int i = 0; i < all[0].num_faces(); ++i) {
    EXPECT_GE(all[0].values(i, sc), 0) << what;
  }
}

TEST(FeatureRobustness, OneFace) {
  Mesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0, 0, 1;
  m.F.resize(1, 3);
  m.F << 0, 2, 1;
  expect_finite(m, "one face");
}

TEST(FeatureRobustness, OpenGridWithBoundary) { expect_finite(grid(5), "grid"); }

TEST(FeatureRobustness, NonManifoldEdge) {
  // Three triangles sharing the edge (0,1), plus a closed tetrahedron sharing vertex 0.
  Mesh m;
  m.V.resize(5, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  m.F.resize(3, 3);
  m.F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  expect_finite(m, "non-manifold fan");
  expect_finite(concat(m, tetrahedron()), "non-manifold + tetrahedron");
}

TEST(FeatureRobustness, SeveralComponents) {
  expect_finite(
      concat(icosphere(1),
             concat(box_mesh(Eigen::Vector3d(3, 0, 0), Eigen::Vector3d::Ones()), grid(3))),
      "three components");
}

TEST(FeatureRobustness, DegenerateFaces) {
  Mesh m = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  m.V.conservativeResize(10, 3);
  m.V.row(8) << 0.5, 1, 1;  // on the edge between corners 6 and 7 (collinear face)
  m.V.row(9) << 0, 0, 0;    // unreferenced vertex
  m.F.conservativeResize(15, 3);
  m.F.row(12) << 6, 7, 8;  // zero area, collinear
  m.F.row(13) << 0, 0, 1;  // repeated vertex
  m.F.row(14) << 3, 3, 3;  // a point
  expect_finite(m, "degenerate faces");
}

TEST(FeatureRobustness, AllFacesDegenerate) {
  Mesh m;
  m.V = Eigen::MatrixXd::Zero(3, 3);
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 2, 1, 0;
  expect_finite(m, "all coincident");
}

TEST(FeatureRobustness, EmptyMesh) {
  Mesh m;
  m.V.resize(0, 3);
  m.F.resize(0, 3);
  const FaceFeatures f = compute_shape_features(m, {});
  EXPECT_EQ(f.num_faces(), 0);
}

TEST(FeatureRobustness, InvalidMeshesThrow) {
  Mesh m = tetrahedron();
  m.F(0, 0) = 9;
  EXPECT_THROW(compute_shape_features(m, {}), PreconditionError);
  Shape s;
  s.name = "bad";
  s.mesh = m;
  EXPECT_THROW(compute_collection_features({s}, {}), InputError);
  Mesh n = tetrahedron();
  n.V(0, 0) = std::nan("");
  EXPECT_THROW(compute_shape_features(n, {}), PreconditionError);
  FeatureOptions o;
  o.weights["nope"] = 1;
  EXPECT_THROW(compute_shape_features(tetrahedron(), o), UsageError);
}

TEST(FeatureOptionsTest, ZeroWeightOmitsColumnsAndChangesTheKey) {
  FeatureOptions o;
  const std::string k0 = o.settings_key();
  o.weights["sdf"] = 0;
  o.weights["gc"] = 0;
  o.weights["agd"] = 2.5;  // non-zero weights do not change the values
  const FaceFeatures f = compute_shape_features(tetrahedron(), o);
  EXPECT_EQ(f.names, (std::vector<std::string>{"agd", "cf", "sc", "normal", "base"}));
  EXPECT_NE(o.settings_key(), k0);
  FeatureOptions p = o;
  p.weights["agd"] = 1;
  EXPECT_EQ(p.settings_key(), o.settings_key());
}

}  // namespace
}  // namespace partsynth

#include "partsynth/core/mesh_shape.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

using namespace partsynth;

namespace {
Eigen::MatrixXd square_vertices() {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  return V;
}
Eigen::MatrixXi square_faces() {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 1, 3, 2;
  return F;
}
}  // namespace

TEST(MeshShape, AValidMeshAndEmptyMatricesHaveNoProblem) {
  EXPECT_FALSE(mesh_shape_problem(square_vertices(), square_faces()));
  EXPECT_FALSE(mesh_shape_problem(Eigen::MatrixXd(), Eigen::MatrixXi()));          // 0 by 0
  EXPECT_FALSE(mesh_shape_problem(Eigen::MatrixXd(0, 2), Eigen::MatrixXi(0, 5)));  // no rows
  EXPECT_NO_THROW(require_mesh_shape("t", square_vertices(), square_faces()));
}

TEST(MeshShape, NamesTheWrongColumnCount) {
  const MeshShapeProblem v = vertices_shape_problem(Eigen::MatrixXd::Zero(4, 2));
  EXPECT_EQ(v.text(), "V: must be #V by 3, got 2 columns");
  const MeshShapeProblem f = mesh_shape_problem(square_vertices(), Eigen::MatrixXi::Zero(2, 4));
  EXPECT_EQ(f.text(), "F: must be #F by 3, got 4 columns");
}

TEST(MeshShape, NamesTheFirstFaceWithABadIndex) {
  Eigen::MatrixXi F = square_faces();
  F(1, 2) = 4;
  EXPECT_EQ(mesh_shape_problem(square_vertices(), F).text(),
            "face 1: vertex index 4 out of range [0, 4)");
  F(0, 0) = -1;
  EXPECT_EQ(mesh_shape_problem(square_vertices(), F).text(),
            "face 0: vertex index -1 out of range [0, 4)");
  // Without a vertex count only negative indices are problems.
  EXPECT_EQ(faces_shape_problem(F).text(), "face 0: vertex index -1 is negative");
  F(0, 0) = 0;
  EXPECT_FALSE(faces_shape_problem(F));
}

TEST(MeshShape, RequireThrowsAPreconditionErrorNamingTheCaller) {
  Eigen::MatrixXi F = square_faces();
  F(0, 1) = 9;
  try {
    require_mesh_shape("face_areas", square_vertices(), F);
    ADD_FAILURE() << "no PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_STREQ(e.what(), "face_areas: face 0: vertex index 9 out of range [0, 4)");
  }
  EXPECT_THROW(require_vertices_shape("x", Eigen::MatrixXd::Zero(1, 4)), PreconditionError);
  EXPECT_THROW(require_faces_shape("x", F, 4), PreconditionError);
}

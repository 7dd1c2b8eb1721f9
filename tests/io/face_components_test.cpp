#include "partsynth/io/face_components.h"

#include <gtest/gtest.h>

namespace partsynth {
namespace {

TEST(FaceComponents, SharedVerticesJoinFaces) {
  Eigen::MatrixXi F(5, 3);
  F << 5, 6, 7,                                // component 0 (first seen)
      0, 1, 2,                                 // component 1
      2, 3, 4,                                 // shares vertex 2 with face 1
      7, 8, 9,                                 // shares vertex 7 with face 0
      10, 11, 12;                              // alone
  Eigen::VectorXi c = face_components(F, 14);  // vertex 13 unused
  Eigen::VectorXi expected(5);
  expected << 0, 1, 1, 0, 2;
  EXPECT_EQ(c, expected);
}

TEST(FaceComponents, ChainMergesLateComponents) {
  Eigen::MatrixXi F(3, 3);
  F << 0, 1, 2, 3, 4, 5, 2, 3, 6;  // third face joins the first two
  Eigen::VectorXi c = face_components(F, 7);
  EXPECT_EQ(c, Eigen::VectorXi::Zero(3));
}

TEST(FaceComponents, Empty) { EXPECT_EQ(face_components(Eigen::MatrixXi(0, 3), 0).size(), 0); }

}  // namespace
}  // namespace partsynth

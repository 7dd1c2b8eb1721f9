#include "partsynth/core/label_set.h"

#include <gtest/gtest.h>

#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"

using namespace partsynth;

TEST(LabelSet, AddIsIdempotentAndAssignsDistinctColors) {
  LabelSet s;
  EXPECT_EQ(s.add("back"), 0);
  EXPECT_EQ(s.add("seat"), 1);
  EXPECT_EQ(s.add("back"), 0);
  EXPECT_EQ(s.size(), 2);
  EXPECT_EQ(*s.find("seat"), 1);
  EXPECT_FALSE(s.find("legs").has_value());
  EXPECT_NE(s.colors[0], s.colors[1]);
}

TEST(InputError, MessageNamesFileElementAndProblem) {
  InputError e("a.off", "line 7", "expected 3 coordinates");
  EXPECT_STREQ(e.what(), "a.off: line 7: expected 3 coordinates");
  EXPECT_EQ(e.element(), "line 7");
}

TEST(ContentHash, ChangesWithGeometryAndLabelsOnly) {
  Shape a;
  a.mesh.V = Eigen::MatrixXd::Identity(3, 3);
  a.mesh.F = Eigen::MatrixXi(1, 3);
  a.mesh.F << 0, 1, 2;
  a.labels = Eigen::VectorXi::Zero(1);
  a.components = Eigen::VectorXi::Zero(1);
  Shape b = a;
  b.name = "other";
  EXPECT_EQ(shape_content_hash(a), shape_content_hash(b));
  b.labels[0] = 1;
  EXPECT_NE(shape_content_hash(a), shape_content_hash(b));
  Shape c = a;
  c.mesh.V(0, 0) += 1e-12;
  EXPECT_NE(shape_content_hash(a), shape_content_hash(c));
  EXPECT_EQ(to_hex(0xabcULL), "0000000000000abc");
}

// Shape::num_components counts ids, whatever their values.
#include <gtest/gtest.h>

#include <climits>

#include "partsynth/core/shape.h"

namespace partsynth {
namespace {

TEST(ShapeComponents, SparseAndExtremeIdsAreCountedWithoutOverflow) {
  Shape s;
  s.components.resize(4);
  s.components << INT_MAX, 0, INT_MAX, 7;  // a PLY component 2147483647: max + 1 overflowed
  EXPECT_EQ(s.num_components(), 3);
  s.components.resize(0);
  EXPECT_EQ(s.num_components(), 0);
  s.components = Eigen::VectorXi::LinSpaced(5, 0, 4);
  EXPECT_EQ(s.num_components(), 5);
}

}  // namespace
}  // namespace partsynth

// The normal-orientation feature (coanalysis/features/normal_orientation.cpp): n · up per face,
// exact on a box.
#include "partsynth/coanalysis/features/normal_orientation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test_meshes.h"

using namespace partsynth;

namespace {

/// box_mesh's faces in order: -z, -z, +z, +z, -y, -y, +y, +y, -x, -x, +x, +x.
Mesh unit_box() { return partsynth::testing::box_mesh({0.5, 1, 0}, {0.5, 1, 0.25}); }

void expect_values(const Eigen::VectorXd& f, const std::vector<double>& expected) {
  ASSERT_EQ(f.size(), static_cast<Eigen::Index>(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_NEAR(f[static_cast<Eigen::Index>(i)], expected[i], 1e-12) << "face " << i;
}

}  // namespace

TEST(NormalOrientation, CosineOfTheFaceNormalAndUp) {
  expect_values(normal_orientation_feature(unit_box(), {0, 1, 0}),
                {0, 0, 0, 0, -1, -1, 1, 1, 0, 0, 0, 0});
  // Up need not be a unit vector; its sign turns the values over.
  expect_values(normal_orientation_feature(unit_box(), {0, 0, -3}),
                {1, 1, -1, -1, 0, 0, 0, 0, 0, 0, 0, 0});
  // Halfway between +x and +y: cos 45° on both.
  const double c = std::sqrt(0.5);
  expect_values(normal_orientation_feature(unit_box(), {1, 1, 0}),
                {0, 0, 0, 0, -c, -c, c, c, -c, -c, c, c});
}

TEST(NormalOrientation, ZeroAreaFacesAndZeroUpGiveZero) {
  Mesh m = unit_box();
  m.F.conservativeResize(13, 3);
  m.F.row(12) << 0, 0, 1;  // no area, no normal
  const Eigen::VectorXd f = normal_orientation_feature(m, {0, 1, 0});
  EXPECT_EQ(f[12], 0.0);
  EXPECT_NEAR(f[6], 1.0, 1e-12);
  EXPECT_EQ(normal_orientation_feature(m, Eigen::Vector3d::Zero()), Eigen::VectorXd::Zero(13));
  EXPECT_EQ(normal_orientation_feature(Mesh{}, {0, 1, 0}).size(), 0);
}

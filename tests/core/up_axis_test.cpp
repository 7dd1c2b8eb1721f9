// The --up option's values (core/up_axis.cpp): signed unit axes, UsageError naming --up otherwise.
#include "partsynth/core/up_axis.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

using partsynth::parse_up_axis;

TEST(UpAxis, AxesWithAnOptionalSign) {
  EXPECT_EQ(parse_up_axis("x"), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(parse_up_axis("y"), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(parse_up_axis("z"), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(parse_up_axis("-y"), Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(parse_up_axis("-z"), Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(parse_up_axis("+z"), Eigen::Vector3d(0, 0, 1));
}

TEST(UpAxis, AnythingElseNamesTheOption) {
  for (const char* bad : {"", "w", "Y", "yy", "--y", "1", "- y"}) {
    try {
      parse_up_axis(bad);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const partsynth::UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("--up"), std::string::npos) << e.what();
    }
  }
}

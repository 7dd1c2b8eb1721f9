#include "partsynth/core/parse_number.h"

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

using namespace partsynth;

TEST(ParseNumber, WholeTextIntegers) {
  EXPECT_EQ(to_int<int>("42"), 42);
  EXPECT_EQ(to_int<int>("+7"), 7);
  EXPECT_EQ(to_int<int>("-3"), -3);
  for (const char* bad : {"", "+", "4 2", " 4", "4 ", "4.0", "0x10", "seven", "++1"})
    EXPECT_FALSE(to_int<int>(bad).has_value()) << "'" << bad << "'";
  // Out of the type's range is not a number of that type.
  EXPECT_FALSE(to_int<int>("2147483648").has_value());
  EXPECT_EQ(to_int<int64_t>("2147483648"), int64_t{2147483648});
  EXPECT_FALSE(to_int<long>("99999999999999999999").has_value());
}

TEST(ParseNumber, WholeTextDoubles) {
  EXPECT_EQ(to_double("0.5"), 0.5);
  EXPECT_EQ(to_double("+1e-3"), 1e-3);
  EXPECT_EQ(to_double("-2"), -2.0);
  for (const char* bad : {"", "1,5", "1.5x", " 1", "1e999999", "."})
    EXPECT_FALSE(to_double(bad).has_value()) << "'" << bad << "'";
  // nan and inf parse; callers that need finite values check.
  ASSERT_TRUE(to_double("nan").has_value());
  EXPECT_TRUE(std::isnan(*to_double("nan")));
  EXPECT_TRUE(std::isinf(*to_double("inf")));
}

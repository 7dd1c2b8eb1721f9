#include "partsynth/core/byte_order.h"

#include <cstdint>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

using namespace partsynth;

TEST(ByteOrder, LoadsBothOrders) {
  const unsigned char b[4] = {0x01, 0x02, 0x03, 0x04};
  EXPECT_EQ(load_le<uint32_t>(b), 0x04030201u);
  EXPECT_EQ(load_bytes<uint32_t>(b, std::endian::big), 0x01020304u);
  EXPECT_EQ(load_bytes<uint16_t>(b + 2, std::endian::big), 0x0304u);
  // 1.0f is 0x3F800000: stored little-endian as 00 00 80 3F.
  const unsigned char one[4] = {0x00, 0x00, 0x80, 0x3F};
  EXPECT_EQ(load_le<float>(one), 1.0f);
}

TEST(ByteOrder, PutLittleEndianRoundTrips) {
  std::string out;
  put_le<uint32_t>(out, 0x04030201u);
  put_le<double>(out, -2.5);
  ASSERT_EQ(out.size(), 12u);
  EXPECT_EQ(out.substr(0, 4), std::string("\x01\x02\x03\x04", 4));
  const auto* p = reinterpret_cast<const unsigned char*>(out.data());
  EXPECT_EQ(load_le<double>(p + 4), -2.5);
}

TEST(ByteOrder, SwapToLittleEndianConvertsBothWays) {
  std::string buf;
  put_le<int32_t>(buf, 7);
  put_le<int32_t>(buf, -8);
  std::string host = buf;
  swap_to_little_endian(host.data(), host.size(), 4);  // little-endian → host order
  int32_t v[2];
  std::memcpy(v, host.data(), 8);
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(v[1], -8);
  swap_to_little_endian(host.data(), host.size(), 4);  // and back
  EXPECT_EQ(host, buf);
}

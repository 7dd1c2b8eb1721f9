#include "partsynth/store/blob_codec.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace partsynth;

TEST(BlobCodec, VerticesAreRowMajorDoubles) {
  Eigen::MatrixXd V(2, 3);
  V << 1, 2, 3, 4, 5, 6;
  const std::string b = encode_vertices(V);
  ASSERT_EQ(b.size(), 48u);
  double second = 0;
  std::memcpy(&second, b.data() + 8, 8);
  EXPECT_EQ(second, 2.0);  // V(0,1), not V(1,0)
  EXPECT_EQ(decode_vertices(b, 2), V);
  EXPECT_TRUE(encode_vertices(Eigen::MatrixXd()).empty());
  EXPECT_EQ(decode_vertices("", 0).rows(), 0);
}

TEST(BlobCodec, Int32ArraysRoundTrip) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 2, 1, 3;
  const std::string b = encode_int32(F);
  ASSERT_EQ(b.size(), 24u);
  EXPECT_EQ(static_cast<unsigned char>(b[4]), 1);  // F(0,1) = 1, little-endian
  EXPECT_EQ(decode_int32(b, 2, 3), F);
  Eigen::VectorXi l(3);
  l << -1, 0, 70000;
  const std::string lb = encode_int32(l);
  ASSERT_EQ(lb.size(), 12u);
  EXPECT_EQ(lb.substr(0, 4), std::string(4, '\xff'));
  EXPECT_EQ(decode_int32_vector(lb, 3), l);
}

TEST(BlobCodec, StringArraysRoundTripAwkwardNames) {
  const std::vector<std::string> names = {"",
                                          "plain",
                                          "q\"uote",
                                          "back\\slash",
                                          "new\nline",
                                          "tab\there",
                                          std::string("ctl\x01", 4),
                                          "ünïcødé ✓"};
  const std::string json = encode_string_array(names);
  EXPECT_EQ(json.find('\n'), std::string::npos);
  EXPECT_EQ(decode_string_array(json), names);
  EXPECT_EQ(encode_string_array({}), "[]");
  EXPECT_EQ(decode_string_array("[]"), std::vector<std::string>{});
}

TEST(BlobCodec, StringArrayTextIsTheTextEarlierVersionsStored) {
  // Byte for byte what the hand-written encoder before nlohmann_json wrote for these names:
  // databases on disk hold this text, and put_shape compares it to see whether a shape changed.
  const std::vector<std::string> names{"seat",      "q\"uote",   "back\\slash",
                                       "new\nline", "tab\there", std::string("ctl\x01", 4),
                                       "ünïcødé ✓"};
  const std::string stored =
      "[\"seat\",\"q\\\"uote\",\"back\\\\slash\",\"new\\nline\",\"tab\\there\","
      "\"ctl\\u0001\",\"ünïcødé ✓\"]";
  EXPECT_EQ(encode_string_array(names), stored);
  EXPECT_EQ(decode_string_array(stored), names);
}

TEST(BlobCodec, StringArrayParserAcceptsJsonAndRejectsGarbage) {
  EXPECT_EQ(decode_string_array(" [ \"a\" , \"\\u00e9\\ud83d\\ude00\\/\" ] "),
            (std::vector<std::string>{"a", "é😀/"}));
  for (const char* bad : {"", "[", "[\"a\"", "[\"a\",]", "[1]", "{}", "[\"a\"] x", "[\"\\x\"]",
                          "[\"\\ud83d\"]", "[\"unterminated]"})
    EXPECT_FALSE(decode_string_array(bad).has_value()) << bad;
}

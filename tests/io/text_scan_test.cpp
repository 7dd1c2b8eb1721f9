#include "partsynth/io/text_scan.h"

#include <gtest/gtest.h>

#include <cmath>

namespace partsynth {
namespace {

TEST(TextScan, LinesAndTokens) {
  text::LineReader lines("a b\r\n\n  c  # x\nlast");
  std::string_view line, tok;
  ASSERT_TRUE(lines.next(line));
  text::Tokens t(line);
  ASSERT_TRUE(t.next(tok));
  EXPECT_EQ(tok, "a");
  ASSERT_TRUE(t.next(tok));
  EXPECT_EQ(tok, "b");
  EXPECT_FALSE(t.next(tok));  // the '\r' is a blank
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "");
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(text::trim(text::strip_comment(line)), "c");
  ASSERT_TRUE(lines.next(line));
  EXPECT_EQ(line, "last");
  EXPECT_EQ(lines.line_no(), 4);
  EXPECT_FALSE(lines.next(line));
  text::Tokens r("cmd  rest of  line  ");
  r.next(tok);
  EXPECT_EQ(r.rest(), "rest of  line");
}

TEST(TextScan, Numbers) {
  int i = 0;
  EXPECT_TRUE(text::parse_int("+42", i));
  EXPECT_EQ(i, 42);
  EXPECT_TRUE(text::parse_int("-7", i));
  EXPECT_FALSE(text::parse_int("4x", i));
  EXPECT_FALSE(text::parse_int("", i));
  EXPECT_FALSE(text::parse_int("99999999999", i));
  double d = 0;
  EXPECT_TRUE(text::parse_double("-.5e1", d));
  EXPECT_EQ(d, -5.0);
  EXPECT_TRUE(text::parse_double("+1", d));
  EXPECT_TRUE(text::parse_double("nan", d));
  EXPECT_TRUE(std::isnan(d));
  EXPECT_FALSE(text::parse_double("1.0.0", d));
  EXPECT_FALSE(text::parse_double("1e999", d));
  std::string s;
  text::append_double(s, 0.1);
  s += ' ';
  text::append_int(s, -12);
  EXPECT_EQ(s, "0.1 -12");
  EXPECT_EQ(text::quoted(std::string(50, 'a')), "'" + std::string(40, 'a') + "...'");
}

}  // namespace
}  // namespace partsynth

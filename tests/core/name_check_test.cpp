// The name rule: valid UTF-8, no control or bidirectional-override characters.
#include "partsynth/core/name_check.h"

#include <gtest/gtest.h>

#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

TEST(NameCheck, OrdinaryNamesPass) {
  for (const std::string name :
       {"seat", "arm rest", "part_3_legs", "Stuhl-Lehne", "chaise \xC3\xA9t\xC3\xA9",
        "\xE6\xA4\x85\xE5\xAD\x90", "\xF0\x9F\xAA\x91", ""})
    EXPECT_EQ(name_problem(name), "") << name;
}

TEST(NameCheck, InvalidUtf8IsRefusedWithItsOffset) {
  EXPECT_EQ(name_problem("seat\xFF"), "byte 4 is not valid UTF-8");
  EXPECT_EQ(name_problem("\xC3"), "byte 0 is not valid UTF-8");              // truncated
  EXPECT_EQ(name_problem("a\xC0\xAF"), "byte 1 is not valid UTF-8");         // overlong '/'
  EXPECT_EQ(name_problem("\xED\xA0\x80"), "byte 0 is not valid UTF-8");      // surrogate
  EXPECT_EQ(name_problem("\xF4\x90\x80\x80"), "byte 0 is not valid UTF-8");  // > U+10FFFF
  EXPECT_EQ(name_problem("\x80x"), "byte 0 is not valid UTF-8");             // continuation
}

TEST(NameCheck, ControlAndBidiCharactersAreRefused) {
  EXPECT_NE(name_problem(std::string("a\0b", 3)).find("control character U+0000 at byte 1"),
            std::string::npos);
  EXPECT_NE(name_problem("line\nbreak").find("U+000A"), std::string::npos);
  EXPECT_NE(name_problem("del\x7F").find("U+007F"), std::string::npos);
  EXPECT_NE(name_problem("c1\xC2\x85").find("U+0085"), std::string::npos);
  for (const char* bidi : {"\xE2\x80\xAA", "\xE2\x80\xAE", "\xE2\x81\xA6", "\xE2\x81\xA9"})
    EXPECT_NE(name_problem(std::string("gpj.") + bidi + "exe").find("bidirectional"),
              std::string::npos)
        << bidi;
  EXPECT_EQ(name_problem("\xE2\x80\xAF"), "");  // U+202F (narrow no-break space) is fine
}

TEST(NameCheck, CheckNameThrowsAPrintableMessage) {
  try {
    check_name(std::string("le\0gs", 5), "labels.csv", "line 4", "label name");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "labels.csv");
    EXPECT_EQ(e.element(), "line 4");
    EXPECT_EQ(e.problem(), "label name 'le\\x00gs' has the control character U+0000 at byte 2");
  }
}

}  // namespace
}  // namespace partsynth

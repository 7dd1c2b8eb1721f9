// The depth-limited JSON parser every untrusted JSON text goes through.
#include "partsynth/core/bounded_json.h"

#include <gtest/gtest.h>

#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

std::string nested_arrays(size_t depth) {
  return std::string(depth, '[') + std::string(depth, ']');
}

TEST(BoundedJson, AcceptsTheLimitAndRefusesOneLevelMore) {
  nlohmann::json j;
  JsonProblem p;
  EXPECT_TRUE(try_parse_bounded_json(nested_arrays(k_max_json_depth), j, p)) << p.message;
  EXPECT_TRUE(j.is_array());
  EXPECT_FALSE(try_parse_bounded_json(nested_arrays(k_max_json_depth + 1), j, p));
  EXPECT_NE(p.message.find("nested deeper than 64 levels"), std::string::npos) << p.message;
  EXPECT_EQ(p.byte, static_cast<size_t>(k_max_json_depth));  // the bracket that opens level 65
}

TEST(BoundedJson, HundredThousandDeepArrayIsRefusedNotACrash) {
  // In a script's "comment": the whole text is refused before nlohmann builds anything.
  const std::string text = "{\"comment\": " + nested_arrays(100000) + ", \"steps\": []}";
  nlohmann::json j;
  JsonProblem p;
  EXPECT_FALSE(try_parse_bounded_json(text, j, p));
  EXPECT_NE(p.message.find("nested deeper"), std::string::npos) << p.message;
  EXPECT_EQ(p.line, 1);
  EXPECT_TRUE(j.is_null());  // untouched
}

TEST(BoundedJson, BracketsInsideStringsDoNotCount) {
  // 200 brackets and escaped quotes inside strings, real nesting 2.
  const std::string text =
      "{\"a\": [\"" + std::string(200, '[') + "\\\"" + std::string(200, '{') + "\\\\\"]}";
  nlohmann::json j;
  JsonProblem p;
  ASSERT_TRUE(try_parse_bounded_json(text, j, p)) << p.message;
  EXPECT_EQ(j["a"][0].get<std::string>().size(), 200u + 1 + 200 + 1);
  EXPECT_EQ(json_depth_exceeded_at(text, 2), std::string_view::npos);
  EXPECT_EQ(json_depth_exceeded_at(text, 1), 6u);  // the '[' after "a":
}

TEST(BoundedJson, NumberOverflowIsAProblemNotAnException) {
  nlohmann::json j;
  JsonProblem p;
  EXPECT_FALSE(try_parse_bounded_json("{\"x\": 1e999999}", j, p));
  EXPECT_NE(p.message.find("number overflow"), std::string::npos) << p.message;
  EXPECT_FALSE(try_parse_bounded_json("[" + std::string(400, '7') + "]", j, p));
  EXPECT_NE(p.message.find("number overflow"), std::string::npos) << p.message;
  // Big but finite numbers stay numbers.
  ASSERT_TRUE(try_parse_bounded_json("[1e308, " + std::string(300, '9') + "]", j, p));
  EXPECT_DOUBLE_EQ(j[0].get<double>(), 1e308);
}

TEST(BoundedJson, SyntaxErrorsNameTheLine) {
  try {
    parse_bounded_json("{\n\"a\": 1,\n\"b\": }\n", "m.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "m.json");
    EXPECT_EQ(e.element(), "line 3");
    EXPECT_NE(e.problem().find("invalid JSON: "), std::string::npos) << e.what();
    EXPECT_EQ(e.problem().find("[json.exception"), std::string::npos) << e.what();
  }
  try {
    parse_bounded_json("[1e999999]", "m.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.element(), "");  // nlohmann gives no position for an overflow
    EXPECT_NE(e.problem().find("numbers must fit a double"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace partsynth

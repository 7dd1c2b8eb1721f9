// Synthesis scripts: validation, replay, errors naming the step, nothing written on failure, and
// the bundled docs/examples/chair.json on the demo's sample collection.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "../explore/explore_fixtures.h"
#include "partsynth/core/error.h"
#include "partsynth/synth/synth_script.h"
#include "test_data.h"

namespace partsynth {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ScriptParse, MalformedJsonNamesTheFile) {
  try {
    parse_script("{\"steps\": [ {\"op\": \"undo\"}, ", "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.json");
    EXPECT_NE(e.problem().find("not valid JSON"), std::string::npos);
  }
}

TEST(ScriptParse, DeepNestingAndNumberOverflowAreInputErrors) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  for (const std::string& text :
       {"{\"comment\": " + deep + ", \"steps\": []}", "[{\"op\": \"undo\", \"x\": " + deep + "}]",
        std::string(R"({"steps": [{"op": "undo", "count": 1e999999}]})")}) {
    try {
      parse_script(text, "s.json");
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "s.json");
      EXPECT_NE(e.problem().find("not valid JSON"), std::string::npos) << e.what();
      EXPECT_TRUE(e.problem().find("nested deeper than 64 levels") != std::string::npos ||
                  e.problem().find("number overflow") != std::string::npos)
          << e.what();
    }
  }
}

TEST(ScriptParse, UnknownStepIsNamedWithItsIndex) {
  try {
    parse_script(R"({"steps": [{"op": "select_shape", "shape": "a"}, {"op": "teleport"}]})",
                 "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.element(), "step 1 (teleport)");
    EXPECT_NE(e.problem().find("unknown operation"), std::string::npos);
  }
}

TEST(ScriptParse, FieldsAreChecked) {
  auto problem = [](const std::string& steps) {
    return error_of([&] { parse_script("{\"steps\": [" + steps + "]}", "s.json"); });
  };
  EXPECT_NE(problem(R"({"op": "select_edge"})").find("missing 'edge'"), std::string::npos);
  EXPECT_NE(problem(R"({"op": "select_edge", "edge": "legs"})").find("P:Q"), std::string::npos);
  EXPECT_NE(problem(R"({"op": "set_parameters", "values": [1, 2, 3]})").find("one or two"),
            std::string::npos);
  EXPECT_NE(problem(R"({"op": "set_parameters", "vals": [1]})").find("unknown field 'vals'"),
            std::string::npos);
  EXPECT_NE(problem(R"({"op": "set_parameters"})").find("exactly one"), std::string::npos);
  EXPECT_NE(problem(R"({"op": "gizmo", "rotate": {"axis": [0, 1]}})").find("axis"),
            std::string::npos);
  EXPECT_NE(problem(R"({"op": "exchange"})").find("exactly one"), std::string::npos);
  EXPECT_NE(problem(R"({"op": "export", "path": "x.stl"})").find(".glb"), std::string::npos);
  EXPECT_NE(problem(R"({"op": "best_fit", "k": 0})").find("k"), std::string::npos);
  EXPECT_NE(problem(R"("undo")").find("object"), std::string::npos);
  EXPECT_EQ(
      problem(R"({"op": "undo", "comment": "fine"}, {"op": "select_edge", "edge": [3, "seat"]})"),
      "");
  // A bare array of steps is accepted too.
  EXPECT_EQ(parse_script(R"([{"op": "redo"}])").steps.size(), 1u);
}

TEST(ScriptRun, ErrorsNameTheStepAndNothingIsWritten) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const auto dir = testing::scratch_dir();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"op": "select_shape", "shape": "no_such_chair"})",
       "step 2 (select_shape): no shape named 'no_such_chair'"},
      {R"({"op": "select_edge", "edge": "legs:back"})", "step 2 (select_edge)"},
      {R"({"op": "select_edge", "edge": "legs:seat"}, {"op": "set_parameters", "values": [1, 2]})",
       "step 3 (set_parameters)"},
      {R"({"op": "exchange", "best_fit": 1})", "step 2 (exchange)"},
      {R"({"op": "relabel_part", "part": "seat", "label": "back"})", "only copied parts"},
      {R"({"op": "undo", "count": 5})", "nothing to undo"},
  };
  for (const auto& [steps, expected] : cases) {
    const Script sc = parse_script(R"({"steps": [{"op": "select_shape", "shape": "chairs_0000"},
                                                   {"op": "export", "path": "early.glb"}, )" +
                                       steps + "]}",
                                   "s.json");
    // The export step before the failing one must not be written.
    Session s(ctx);
    const std::string msg = error_of([&] {
      const ScriptRun run = run_script(s, sc, dir);
      write_exports(run, *ctx);
    });
    EXPECT_NE(msg.find("s.json: step"), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
    EXPECT_TRUE(std::filesystem::is_empty(dir)) << msg;
  }
}

TEST(ScriptRun, StepsApplyInOrder) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  const auto dir = testing::scratch_dir();
  const Script sc = parse_script(R"({"steps": [
      {"op": "select_shape", "first_with_labels": ["legs", "back"], "without_labels": ["arm"]},
      {"op": "select_edge", "edge": "legs:seat"},
      {"op": "set_parameters", "range_fraction": [0.5]},
      {"op": "gizmo", "translate": [0, 0.01, 0]},
      {"op": "set_parameters", "delta": [0.0]},
      {"op": "best_fit", "all_relations": true, "k": 3, "exclude_self": true},
      {"op": "copy_part", "part": "legs", "to": "seat", "translate": [0.02, 0, 0.02]},
      {"op": "delete_edge"},
      {"op": "undo"}, {"op": "redo"},
      {"op": "export", "path": "mid.obj"},
      {"op": "select_edge", "edge": "legs:seat"},
      {"op": "exchange", "best_fit": 1}
  ]})");
  Session s(ctx);
  const ScriptRun run = run_script(s, sc, dir);
  ASSERT_EQ(run.steps.size(), 13u);
  EXPECT_EQ(run.steps[2].result["moves"].size(), 4u);
  EXPECT_EQ(run.steps[5].result.size(), 3u);
  EXPECT_EQ(run.steps[6].result["added_parts"].size(), 1u);
  ASSERT_EQ(run.exports.size(), 1u);
  EXPECT_EQ(run.exports[0].first, dir / "mid.obj");
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // run_script writes nothing itself
  write_exports(run, *ctx);
  EXPECT_TRUE(std::filesystem::exists(dir / "mid.obj"));
  EXPECT_GT(run.steps[12].result["new_parts"].size(), 0u);
}

// The bundled example on the demo's collection (`partsynth sample --family chairs --count 400
// --seed 1`, analyzed like `partsynth analyze`).
TEST(ScriptRun, BundledChairExampleWorksOnTheDemoCollection) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 400, 1);
  const Script sc =
      load_script(std::filesystem::path(PARTSYNTH_SOURCE_DIR) / "docs" / "examples" / "chair.json");
  Session s(ctx);
  const ScriptRun run = run_script(s, sc, testing::scratch_dir());
  int exchanges = 0;
  for (const StepReport& r : run.steps)
    if (r.op == "exchange") {
      ++exchanges;
      for (const auto& q : r.result["quality"]) {
        EXPECT_LE(q["surface_gap"].get<double>(), 0.01) << r.result.dump();
        EXPECT_LE(q["center_gap"].get<double>(), 1e-9);
        EXPECT_TRUE(q["same_side"].get<bool>());
      }
    }
  EXPECT_EQ(exchanges, 2);
  std::set<int> sources;
  for (const FaceSource& f : s.shape().geometry->provenance) sources.insert(f.shape);
  EXPECT_EQ(sources.size(), 3u);
}

}  // namespace
}  // namespace partsynth

// `partsynth explore` and `partsynth synth` as a user runs them (the built binary; skipped when it
// has not been built), on a small analyzed sample database.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "analyzed_db_fixture.h"
#include "run_cli.h"
#include "test_data.h"

namespace partsynth {
namespace {

/// A database of 40 sample chairs, imported and analyzed once per test process.
std::filesystem::path chair_db() {
  static const std::filesystem::path path = testing::analyzed_chairs_db("synth-cli-db");
  return path;
}

#define REQUIRE_BINARY()                                                         \
  do {                                                                           \
    if (!std::filesystem::exists(testing::cli_binary()))                         \
      GTEST_SKIP() << "partsynth binary not built at " << testing::cli_binary(); \
  } while (0)

using testing::q;

TEST(CliExplore, PrintsBestFitsAsJson) {
  REQUIRE_BINARY();
  const auto dir = testing::scratch_dir();
  const auto r =
      testing::run_cli("explore " + q(chair_db()) +
                           " --shape chairs_0000 --edge legs:seat --set 0.5 --all-relations "
                           "--omega 1 --k 4 --exclude-self --json",
                       dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["best_fits"].size(), 4u);
  for (const auto& f : j["best_fits"]) EXPECT_NE(f["name"], "chairs_0000");
  EXPECT_EQ(j["edit"]["moves"].size(), j["edit"]["edges"].size());  // legs move, one per edge
  EXPECT_EQ(j["edge"]["relation"], "seat-legs");
  // Single-relation fits (eq. 4.10) in text form.
  const auto t =
      testing::run_cli("explore " + q(chair_db()) + " --shape chairs_0000 --edge 0:2", dir);
  EXPECT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("best fitting seat-legs edges"), std::string::npos) << t.out;
}

TEST(CliExplore, BadRequestsAreUsageErrors) {
  REQUIRE_BINARY();
  const auto dir = testing::scratch_dir();
  const std::string db = q(chair_db());
  const auto unknown =
      testing::run_cli("explore " + db + " --shape nope --edge legs:seat --set 0", dir);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no shape named 'nope'"), std::string::npos) << unknown.err;
  const auto apart =
      testing::run_cli("explore " + db + " --shape chairs_0000 --edge legs:back --set 0", dir);
  EXPECT_EQ(apart.exit_code, 2);
  EXPECT_NE(apart.err.find("not adjacent"), std::string::npos) << apart.err;
  const auto clamp =
      testing::run_cli("explore " + db + " --shape chairs_0000 --edge legs:seat --set 99", dir);
  EXPECT_EQ(clamp.exit_code, 0);
  EXPECT_NE(clamp.err.find("clamped"), std::string::npos) << clamp.err;
  const auto bad =
      testing::run_cli("explore " + db + " --shape chairs_0000 --edge legs:seat --set x", dir);
  EXPECT_EQ(bad.exit_code, 2);
}

TEST(CliSynth, ReplaysAScriptAndWritesAValidGlb) {
  REQUIRE_BINARY();
  const auto dir = testing::scratch_dir();
  const auto out = dir / "chair.glb";
  const auto r = testing::run_cli(
      "synth " + q(chair_db()) + " --script " +
          q(std::filesystem::path(PARTSYNTH_SOURCE_DIR) / "docs/examples/chair.json") + " -o " +
          q(out),
      dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
  ASSERT_TRUE(std::filesystem::exists(out));
  if (std::system("node --version >/dev/null 2>&1") == 0) {
    const std::string cmd = "cd " + q(PARTSYNTH_SOURCE_DIR) + " && node tools/validate-gltf.mjs " +
                            q(out) + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
  }
}

TEST(CliSynth, BadScriptsNameTheStepAndWriteNothing) {
  REQUIRE_BINARY();
  const auto dir = testing::scratch_dir();
  const auto out = dir / "out.glb";
  struct Case {
    std::string script;
    int exit_code;
    std::string message;
  };
  const std::vector<Case> cases = {
      {R"({"steps": [{"op": "select_shape", "shape": "chairs_0000"}, {"op": "fly"}]})", 3,
       "step 1 (fly): unknown operation"},
      {R"({"steps": [{"op": "select_shape", "shape": "chairs_0000"},)", 3, "not valid JSON"},
      {R"({"steps": [{"op": "select_shape", "shape": "chairs_0000"}, {"op": "export", "path": "early.obj"},
                     {"op": "select_edge", "edge": "legs:back"}]})",
       2, "step 2 (select_edge)"},
      {R"({"steps": [{"op": "select_shape", "shape": "chairs_9999"}]})", 2,
       "step 0 (select_shape): no shape named"},
      // Hostile scripts: a 100,000-deep comment (exit 139 before) and number overflow (exit 1).
      {"{\"comment\": " + std::string(100000, '[') + std::string(100000, ']') + ", \"steps\": []}",
       3, "nested deeper than 64 levels"},
      {R"({"steps": [{"op": "undo", "count": 1e999999}]})", 3, "number overflow"},
      {R"({"steps": [{"op": "undo", "count": )" + std::string(400, '9') + "}]}", 3,
       "number overflow"},
  };
  for (const Case& c : cases) {
    const auto script = dir / "script.json";
    std::ofstream(script) << c.script;
    const auto r = testing::run_cli(
        "synth " + q(chair_db()) + " --script " + q(script) + " -o " + q(out), dir);
    EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(dir / "early.obj"));
    EXPECT_FALSE(
        std::filesystem::exists(std::filesystem::current_path() / "early.obj"));  // cwd-relative
  }
}

}  // namespace
}  // namespace partsynth

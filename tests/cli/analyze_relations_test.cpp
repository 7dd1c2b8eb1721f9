// End-to-end: `analyze` and `relations` on a sample collection and on the real chairs.
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run_cli.h"
#include "test_data.h"

namespace fs = std::filesystem;
using partsynth::testing::q;
using partsynth::testing::run_cli;
using partsynth::testing::scratch_dir;

namespace {

const nlohmann::json* find_relation(const nlohmann::json& j, const std::string& a,
                                    const std::string& b) {
  for (const auto& r : j["relations"])
    if ((r["name_a"] == a && r["name_b"] == b) || (r["name_a"] == b && r["name_b"] == a)) return &r;
  return nullptr;
}
}  // namespace

TEST(CliAnalyze, SampleChairsAnalyzeRelationsPlotAndCache) {
  const fs::path dir = scratch_dir();
  const fs::path db = dir / "c.psdb";
  ASSERT_EQ(run_cli("sample --family chairs --count 30 -o " + q(dir / "c") + " -q", dir).exit_code,
            0);
  ASSERT_EQ(run_cli("import " + q(dir / "c") + " -o " + q(db) + " -q", dir).exit_code, 0);
  // Relations before analysis: a usage error that says what to do.
  auto early = run_cli("relations " + q(db), dir);
  EXPECT_EQ(early.exit_code, 2);
  EXPECT_NE(early.err.find("partsynth analyze"), std::string::npos) << early.err;

  auto a = run_cli("analyze " + q(db) + " --json -q", dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto ja = nlohmann::json::parse(a.out);
  EXPECT_EQ(ja["computed"], 30);
  EXPECT_EQ(ja["reused"], 0);
  auto again = nlohmann::json::parse(run_cli("analyze " + q(db) + " --json -q", dir).out);
  EXPECT_EQ(again["computed"], 0);
  EXPECT_EQ(again["reused"], 30);

  auto r = run_cli("relations " + q(db) + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto jr = nlohmann::json::parse(r.out);
  const auto* legs = find_relation(jr, "legs", "seat");
  ASSERT_NE(legs, nullptr) << r.out.substr(0, 2000);
  EXPECT_GT((*legs)["num_edges"].get<int>(), 30);
  EXPECT_EQ((*legs)["kept"].size(), 4u);
  EXPECT_EQ((*legs)["variance"].size(), 4u);
  EXPECT_TRUE((*legs)["kept"][1].get<bool>());  // d_xz
  EXPECT_TRUE((*legs)["kept"][3].get<bool>());  // s
  EXPECT_NE((*legs)["mode"], "none");
  ASSERT_NE(find_relation(jr, "back", "seat"), nullptr);

  auto table = run_cli("relations " + q(db) + " --covariance", dir);
  ASSERT_EQ(table.exit_code, 0);
  EXPECT_NE(table.out.find("seat-legs"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("covariance"), std::string::npos);
  EXPECT_NE(table.out.find("PC variances"), std::string::npos);

  auto plot = run_cli("relations " + q(db) + " --plot " + q(dir / "plots"), dir);
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  int svgs = 0;
  for (const auto& e : fs::directory_iterator(dir / "plots")) {
    ASSERT_EQ(e.path().extension(), ".svg");
    std::ifstream in(e.path());
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find("<circle"), std::string::npos) << e.path();
    ++svgs;
  }
  EXPECT_EQ(svgs, static_cast<int>(jr["relations"].size()));

  auto info = nlohmann::json::parse(run_cli("info " + q(db) + " --json --shapes", dir).out);
  EXPECT_TRUE(info["analyzed"].get<bool>());
  EXPECT_GT(info["adjacency_edges"].get<int>(), 60);
  EXPECT_GE(info["per_shape"][0]["adjacencies"].size(), 2u);
}

TEST(CliAnalyze, RealChairsListBackSeatAndLegsSeat) {
  const fs::path chairs = partsynth::testing::datasets_dir() / "coseg-chairs";
  PARTSYNTH_REQUIRE_DATASET(chairs);
  const fs::path dir = scratch_dir();
  const fs::path db = dir / "chairs.psdb";
  ASSERT_EQ(run_cli("import " + q(chairs) + " -o " + q(db) + " --label-names " +
                        q(chairs / "labels.csv") + " -q",
                    dir)
                .exit_code,
            0);
  auto a = run_cli("analyze " + q(db) + " -q", dir);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  auto r = run_cli("relations " + q(db) + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto jr = nlohmann::json::parse(r.out);
  EXPECT_EQ(jr["shapes"], 23);
  const auto* legs = find_relation(jr, "legs", "seat");
  const auto* back = find_relation(jr, "back", "seat");
  ASSERT_NE(legs, nullptr);
  ASSERT_NE(back, nullptr);
  EXPECT_EQ((*legs)["num_edges"], 72);
  EXPECT_EQ((*back)["num_edges"], 21);
  EXPECT_EQ((*legs)["mode"], "two_pcs");
  EXPECT_EQ((*legs)["pc_variances"].size(), 3u);  // d_xz, θ, s kept; d_y dropped
  EXPECT_FALSE((*legs)["kept"][0].get<bool>());
}

TEST(CliAnalyze, BadOptionsAreUsageErrors) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(run_cli("sample --family vases --count 3 -o " + q(dir / "v") + " -q", dir).exit_code,
            0);
  ASSERT_EQ(run_cli("import " + q(dir / "v") + " -o " + q(dir / "v.psdb") + " -q", dir).exit_code,
            0);
  auto up = run_cli("analyze " + q(dir / "v.psdb") + " --up w", dir);
  EXPECT_EQ(up.exit_code, 2);
  EXPECT_NE(up.err.find("--up"), std::string::npos);
  EXPECT_EQ(run_cli("analyze " + q(dir / "v.psdb") + " --gap -1", dir).exit_code, 2);
  EXPECT_EQ(run_cli("analyze " + q(dir / "missing.psdb"), dir).exit_code, 4);
}

// `partsynth coanalyze` and `partsynth eval` run as a user would, on a small sample collection:
// labels written, accuracy reported, bad ground truth rejected with exit code 3 naming the file,
// a failing co-analysis leaves the database unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_cli.h"
#include "test_data.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;
using testing::q;
using testing::run_cli;

class CoanalyzeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::scratch_dir();
    ASSERT_EQ(run_cli("-q sample --family chairs --count 5 --seed 3 -o " + q(dir_ / "s"), dir_).exit_code, 0);
    ASSERT_EQ(run_cli("-q import " + q(dir_ / "s") + " -o " + q(db()), dir_).exit_code, 0);
  }
  fs::path db() const { return dir_ / "c.psdb"; }
  fs::path dir_;
};

TEST_F(CoanalyzeCli, WritesLabelsAndEvaluates) {
  auto r = run_cli("-q coanalyze " + q(db()) + " --segments 6 --clusters 3 --refine --json", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["labels"], nlohmann::json({"label0", "label1", "label2"}));
  EXPECT_EQ(j["shapes"], 5);
  r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "s" / "gt") + " --json", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto e = nlohmann::json::parse(r.out);
  EXPECT_GE(e["overall"].get<double>(), 0.0);
  EXPECT_LE(e["overall"].get<double>(), 1.0);
  EXPECT_EQ(e["shapes"].size(), 5u);
  r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "s" / "gt"), dir_);
  EXPECT_NE(r.out.find("labeling accuracy over 5 shapes"), std::string::npos) << r.out;
}

TEST_F(CoanalyzeCli, BadGroundTruthExitsWithCode3) {
  fs::copy(dir_ / "s" / "gt", dir_ / "gt");
  std::string first;
  for (const auto& e : fs::directory_iterator(dir_ / "gt")) first = e.path().string();
  // Wrong face count.
  { std::ofstream(first) << "0\n1\n"; }
  auto r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "gt"), dir_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(fs::path(first).filename().string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("faces"), std::string::npos) << r.err;
  // Missing file.
  fs::remove(first);
  r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "gt"), dir_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(fs::path(first).filename().string()), std::string::npos) << r.err;
  // Bad label-name CSV.
  { std::ofstream(dir_ / "bad.csv") << "shape,label\n1,2\n"; }
  r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "s" / "gt") + " --label-names " +
                  q(dir_ / "bad.csv"), dir_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("bad.csv"), std::string::npos) << r.err;
}

TEST_F(CoanalyzeCli, FailureLeavesTheDatabaseUnchanged) {
  const auto before = run_cli("info " + q(db()) + " --json", dir_);
  ASSERT_EQ(before.exit_code, 0);
  auto r = run_cli("-q coanalyze " + q(db()) + " --segments 2 --clusters 500", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("500 clusters"), std::string::npos) << r.err;
  r = run_cli("-q coanalyze " + q(db()) + " --weights nope=1", dir_);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown feature 'nope'"), std::string::npos) << r.err;
  EXPECT_EQ(run_cli("info " + q(db()) + " --json", dir_).out, before.out);
}

}  // namespace
}  // namespace partsynth

// `partsynth coanalyze` and `partsynth eval` run as a user would, on a small sample collection:
// labels written, accuracy reported, bad ground truth rejected with exit code 3 naming the file,
// a failing co-analysis leaves the database unchanged.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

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
    ASSERT_EQ(
        run_cli("-q sample --family chairs --count 5 --seed 3 -o " + q(dir_ / "s"), dir_).exit_code,
        0);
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

// A COSEG-style labels.csv next to the ground truth, not given: the score is of the raw .seg
// numbers, so eval says the CSV is there (and is silent once it is given).
TEST_F(CoanalyzeCli, EvalWarnsOfAnUnusedLabelNameFile) {
  ASSERT_EQ(run_cli("-q coanalyze " + q(db()) + " --clusters 3", dir_).exit_code, 0);
  auto r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "s" / "gt"), dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("--label-names"), std::string::npos) << r.err;
  {
    std::ofstream csv(dir_ / "s" / "labels.csv");
    csv << "shape,label,name\n";
    for (const auto& e : fs::directory_iterator(dir_ / "s" / "gt"))
      for (int l = 0; l < 4; ++l)
        csv << e.path().stem().string() << "," << l << ",part" << l << "\n";
  }
  r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "s" / "gt"), dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find((dir_ / "s" / "labels.csv").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("without --label-names"), std::string::npos) << r.err;
  r = run_cli("-q eval " + q(db()) + " --gt " + q(dir_ / "s" / "gt") + " --label-names " +
                  q(dir_ / "s" / "labels.csv"),
              dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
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
                  q(dir_ / "bad.csv"),
              dir_);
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

// `eval` with a PSB gt_all folder (GT/<id>/<id>_<k>.seg): the stored segmentation against every
// human segmentation, averaged. With segmentation = the shape's own labels and two references —
// the labels themselves and one segment for the whole mesh — the Rand Index error is
// (0 + (1 − Σ C(n_i,2)/C(n,2))) / 2 exactly (n_i = faces per label), and the GCE is 0 (each
// segment lies inside the reference's segment).
TEST_F(CoanalyzeCli, EvalOnAGtAllFolderAveragesOverTheHumanSegmentations) {
  auto r = run_cli("-q segment " + q(db()) + " --method labels", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path gt_all = dir_ / "gt_all";
  std::map<std::string, double> expected;
  for (const auto& e : fs::directory_iterator(dir_ / "s" / "gt")) {
    const std::string id = e.path().stem().string();
    std::ifstream in(e.path());
    std::map<int, double> sizes;
    std::vector<int> ids;
    for (int v; in >> v;) ids.push_back(v), sizes[v] += 1;
    ASSERT_GT(ids.size(), 1u);
    fs::create_directories(gt_all / id);
    fs::copy_file(e.path(), gt_all / id / (id + "_0.seg"));
    std::ofstream one(gt_all / id / (id + "_1.seg"));
    for (size_t f = 0; f < ids.size(); ++f) one << "0\n";
    const double n = static_cast<double>(ids.size());
    double same = 0;
    for (const auto& [label, count] : sizes) same += count * (count - 1) / 2;
    expected[id] = (1.0 - same / (n * (n - 1) / 2)) / 2;
  }
  ASSERT_EQ(expected.size(), 5u);
  r = run_cli("-q eval " + q(db()) + " --gt " + q(gt_all) + " --json", dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["measure"], "segmentation");
  ASSERT_EQ(j["shapes"].size(), 5u);
  double mean = 0;
  for (const auto& x : j["shapes"]) {
    const std::string id = x["shape"];
    ASSERT_TRUE(expected.count(id)) << id;
    EXPECT_EQ(x["references"], 2);
    EXPECT_NEAR(x["scores"]["rand_index"].get<double>(), expected[id], 1e-12) << id;
    EXPECT_GT(x["scores"]["rand_index"].get<double>(), 0.05) << id;  // the labels split the mesh
    EXPECT_NEAR(x["scores"]["gce"].get<double>(), 0.0, 1e-12) << id;
    mean += expected[id] / 5;
  }
  EXPECT_NEAR(j["overall"]["rand_index"].get<double>(), mean, 1e-12);
  // The text form prints the same overall figure.
  r = run_cli("-q eval " + q(db()) + " --gt " + q(gt_all), dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", mean);
  EXPECT_NE(r.out.find(buf), std::string::npos) << r.out;
  // A human segmentation with a wrong face count: exit 3 naming the file.
  const std::string id = expected.begin()->first;
  { std::ofstream(gt_all / id / (id + "_1.seg")) << "0\n0\n"; }
  r = run_cli("-q eval " + q(db()) + " --gt " + q(gt_all), dir_);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(id + "_1.seg"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace partsynth

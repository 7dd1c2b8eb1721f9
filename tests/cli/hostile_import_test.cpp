// `partsynth import` on hostile collections: every refusal is exit 3 with the file and element
// named and no database written; a sparse component id imports and `info` counts it right.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.h"
#include "test_data.h"

namespace fs = std::filesystem;
using partsynth::testing::q;
using partsynth::testing::run_cli;
using partsynth::testing::scratch_dir;

namespace {

const char* k_hostile_tet =
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

void write_text(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Import `input` into `dir`/out.psdb; expect exit 3, `message` on stderr and no database.
void expect_refused_import(const fs::path& dir, const fs::path& input, const std::string& message,
                           const std::string& extra_args = "") {
  const fs::path db = dir / "out.psdb";
  const auto r = run_cli("import " + q(input) + " -o " + q(db) + " --quiet " + extra_args, dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(db));
}

TEST(CliHostileImport, FarAwayCoordinateIsExit3) {
  const fs::path scratch = scratch_dir();
  const fs::path dir = scratch / "far";
  write_text(dir / "1.off", k_hostile_tet);
  write_text(dir / "2.off",
             "OFF\n4 4 0\n0 0 0\n1 0 0\n0 -5e303 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  expect_refused_import(scratch, dir,
                        "2.off: vertex 2: coordinate -5e+303 is outside the accepted range");
}

TEST(CliHostileImport, ManifestNumberOverflowAndDepthAreExit3) {
  const fs::path scratch = scratch_dir();
  const fs::path dir = scratch / "manifest";
  write_text(dir / "a.off", k_hostile_tet);
  write_text(dir / "m1.json", R"({"labels": [{"name": "a", "color": [1e999999, 0, 0]}],
                                  "shapes": [{"mesh": "a.off"}]})");
  expect_refused_import(scratch, dir / "m1.json", "number overflow");
  write_text(dir / "m2.json",
             "{\"shapes\": [{\"mesh\": \"a.off\", \"n\": " + std::string(400, '4') + "}]}");
  expect_refused_import(scratch, dir / "m2.json", "number overflow");
  write_text(dir / "m3.json", "{\"family\": " + std::string(100000, '[') +
                                  std::string(100000, ']') + ", \"shapes\": []}");
  expect_refused_import(scratch, dir / "m3.json", "nested deeper than 64 levels");
  write_text(dir / "m4.json", R"({"shapes": [{"mesh": "a.off", "name": "a\u202Eb"}]})");
  expect_refused_import(scratch, dir / "m4.json", "shapes[0]: shape name");
}

TEST(CliHostileImport, CsvLabelNameWithInvalidUtf8IsExit3) {
  const fs::path scratch = scratch_dir();
  const fs::path dir = scratch / "csv";
  write_text(dir / "1.off", k_hostile_tet);
  write_text(dir / "1.seg", "0\n0\n1\n1\n");
  write_text(dir / "labels.csv", "shape,label,name\n1,0,seat\n1,1,ba\xFFk\n");
  expect_refused_import(scratch, dir, "labels.csv: line 3: label name",
                        "--label-names " + q(dir / "labels.csv"));
}

TEST(CliHostileImport, PlyComponentIdIntMaxImportsAndInfoCountsIt) {
  const fs::path scratch = scratch_dir();
  const fs::path dir = scratch / "ply";
  write_text(dir / "1.ply",
             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
             "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
             "property int component\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
             "3 0 1 2 2147483647\n3 0 1 3 2147483647\n");
  const fs::path db = scratch / "ply.psdb";
  auto r = run_cli("import " + q(dir) + " -o " + q(db) + " --quiet", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("info " + q(db) + " --json --shapes", scratch);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["per_shape"].size(), 1u) << r.out;
  EXPECT_EQ(j["per_shape"][0]["components"], 1) << r.out;  // printed -2147483648 before
}

}  // namespace

// End-to-end: the CLI as a user runs it — sample, import, info, export — and its errors.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../store/store_test_shapes.h"
#include "run_cli.h"
#include "test_data.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using partsynth::testing::q;
using partsynth::testing::run_cli;
using partsynth::testing::scratch_dir;

TEST(CliImport, RealCosegChairsThroughLabelCsv) {
  const fs::path chairs = partsynth::testing::datasets_dir() / "coseg-chairs";
  PARTSYNTH_REQUIRE_DATASET(chairs);
  const fs::path dir = scratch_dir();
  const fs::path db = dir / "chairs.psdb";
  auto r = run_cli("import " + q(chairs) + " -o " + q(db) + " --label-names " +
                       q(chairs / "labels.csv") + " --quiet",
                   dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto info = run_cli("info " + q(db) + " --json", dir);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["shapes"], 23);
  std::set<std::string> names;
  for (auto& l : j["labels"]) names.insert(l["name"].get<std::string>());
  EXPECT_EQ(names, (std::set<std::string>{"back", "seat", "legs"}));
  EXPECT_EQ(j["unlabeled_faces"], 0);
  // Every chair has a seat and legs; 0.off and 22.off have no back (README of the dataset).
  for (auto& l : j["labels"]) {
    const int expected = l["name"] == "back" ? 21 : 23;
    EXPECT_EQ(l["shapes"], expected) << l["name"];
  }
  // Re-import skips every unchanged shape.
  auto again = run_cli("import " + q(chairs) + " -o " + q(db) + " --label-names " +
                           q(chairs / "labels.csv") + " --json --quiet",
                       dir);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  auto ja = nlohmann::json::parse(again.out);
  EXPECT_EQ(ja["written"], 0);
  EXPECT_EQ(ja["skipped"], 23);
}

TEST(CliSample, SampleImportInfoExportRoundTrip) {
  const fs::path dir = scratch_dir();
  auto s =
      run_cli("sample --family vases --count 12 --seed 7 -o " + q(dir / "vases") + " --quiet", dir);
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(fs::exists(dir / "vases" / "manifest.json"));
  auto imp = run_cli("import " + q(dir / "vases") + " -o " + q(dir / "v.psdb") + " --quiet", dir);
  ASSERT_EQ(imp.exit_code, 0) << imp.err;
  auto info = run_cli("info " + q(dir / "v.psdb") + " --json --shapes", dir);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["shapes"], 12);
  EXPECT_EQ(j["per_shape"].size(), 12u);
  std::set<std::string> names;
  for (auto& l : j["labels"]) names.insert(l["name"].get<std::string>());
  EXPECT_TRUE(names.count("body") && names.count("neck") && names.count("base"));
  const std::string first = j["per_shape"][0]["name"];
  for (const char* ext : {".obj", ".ply", ".glb"}) {
    const fs::path out = dir / (std::string("out") + ext);
    auto e = run_cli("export " + q(dir / "v.psdb") + " --shape " + first + " -o " + q(out), dir);
    ASSERT_EQ(e.exit_code, 0) << e.err;
    EXPECT_GT(fs::file_size(out), 100u) << out;
  }
}

TEST(CliErrors, DistinctExitCodesAndNoOutputLeft) {
  const fs::path dir = scratch_dir();
  // Usage: unknown subcommand, bad family.
  EXPECT_EQ(run_cli("frobnicate", dir).exit_code, 2);
  auto fam = run_cli("sample --family teapots -o " + q(dir / "x"), dir);
  EXPECT_EQ(fam.exit_code, 2);
  EXPECT_NE(fam.err.find("teapots"), std::string::npos) << fam.err;
  EXPECT_FALSE(fs::exists(dir / "x"));
  // Input: a collection with a truncated mesh -> exit 3, message names file and element, no DB.
  fs::create_directories(dir / "bad");
  std::ofstream(dir / "bad" / "1.off") << "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n";
  auto bad = run_cli("import " + q(dir / "bad") + " -o " + q(dir / "bad.psdb"), dir);
  EXPECT_EQ(bad.exit_code, 3) << bad.err;
  EXPECT_NE(bad.err.find("1.off"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad.psdb"));
  // Missing input folder -> exit 3.
  auto missing = run_cli("import " + q(dir / "nope") + " -o " + q(dir / "n.psdb"), dir);
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "n.psdb"));
  // A file that is not a database -> store error 4, nothing written.
  std::ofstream(dir / "text.psdb") << "hello\n";
  auto notdb = run_cli("info " + q(dir / "text.psdb"), dir);
  EXPECT_EQ(notdb.exit_code, 4) << notdb.err;
  // --help works everywhere.
  for (const char* c : {"sample", "import", "info", "export"})
    EXPECT_EQ(run_cli(std::string(c) + " --help", dir).exit_code, 0) << c;
}

TEST(CliErrors, EveryBadInputCaseExitsThreeNamesTheProblemAndWritesNothing) {
  struct Case {
    const char* name;
    const char* mesh_file;
    const char* mesh;
    const char* seg;     // nullptr: no label file
    const char* expect;  // a piece of the message
  };
  const Case cases[] = {
      {"truncated", "1.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", nullptr, "1.off"},
      {"wrong-count", "1.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", nullptr, "1.off"},
      {"non-numeric", "1.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", nullptr, "line 4"},
      {"index-range", "1.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", nullptr, "face 0"},
      {"nan", "1.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", nullptr, "vertex 1"},
      {"zero-faces", "1.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", nullptr, "1.off"},
      {"label-count", "1.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "1\n2\n", "1.seg"},
      {"unknown-format", "1.xyz", "hello\n", nullptr, "1.xyz"},
  };
  const fs::path dir = scratch_dir();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path in = dir / c.name;
    fs::create_directories(in);
    std::ofstream(in / c.mesh_file) << c.mesh;
    if (c.seg) std::ofstream(in / "1.seg") << c.seg;
    const fs::path db = dir / (std::string(c.name) + ".psdb");
    // A folder with an unknown format holds no meshes: import the file through a manifest.
    std::string input = q(in);
    if (std::string(c.mesh_file) == "1.xyz") {
      std::ofstream(in / "manifest.json") << R"({"shapes":[{"name":"1","mesh":"1.xyz"}]})";
      input = q(in / "manifest.json");
    }
    auto r = run_cli("import " + input + " -o " + q(db), dir);
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one clear error: " << r.err;
    EXPECT_FALSE(fs::exists(db));
  }
}

namespace {

/// Write `parts` (mesh, raw label) as one OFF file with a .seg beside it.
void write_off_with_seg(const fs::path& folder, const std::string& name,
                        const std::vector<std::pair<partsynth::Mesh, int>>& parts) {
  fs::create_directories(folder);
  int nv = 0, nf = 0;
  for (const auto& [m, l] : parts) nv += m.num_vertices(), nf += m.num_faces();
  std::ofstream off(folder / (name + ".off"));
  std::ofstream seg(folder / (name + ".seg"));
  off << "OFF\n" << nv << " " << nf << " 0\n";
  for (const auto& [m, l] : parts)
    for (int v = 0; v < m.num_vertices(); ++v)
      off << m.V(v, 0) << " " << m.V(v, 1) << " " << m.V(v, 2) << "\n";
  int base = 0;
  for (const auto& [m, l] : parts) {
    for (int f = 0; f < m.num_faces(); ++f) {
      off << "3 " << base + m.F(f, 0) << " " << base + m.F(f, 1) << " " << base + m.F(f, 2) << "\n";
      seg << l << "\n";
    }
    base += m.num_vertices();
  }
}

}  // namespace

// thesis §4.3.1: same-label parts whose triangles intersect are one part; `info` counts parts as
// `analyze` has them (from the stored analysis) and, before the analysis, does not count them.
TEST(CliInfo, PartsPerLabelAreCountedAfterMerging) {
  using partsynth::testing::box_mesh;
  const fs::path dir = scratch_dir();
  write_off_with_seg(dir / "c", "1",
                     {{box_mesh({0, 0.5, 0}, {0.5, 0.5, 0.5}), 0},      // two interpenetrating
                      {box_mesh({0.3, 0.8, 0.3}, {0.5, 0.5, 0.5}), 0},  // boxes of label 0
                      {box_mesh({0, 1.6, 0}, {1.0, 0.1, 1.0}), 1}});    // and a slab on top
  ASSERT_EQ(
      run_cli("import " + q(dir / "c") + " -o " + q(dir / "c.psdb") + " --quiet", dir).exit_code,
      0);
  auto info = [&] {
    auto r = run_cli("info " + q(dir / "c.psdb") + " --json --shapes", dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  auto label_of = [](const nlohmann::json& j, const std::string& label) {
    for (const auto& l : j["labels"])
      if (l["name"] == label) return l;
    ADD_FAILURE() << "no label " << label << " in " << j.dump();
    return nlohmann::json();
  };
  // Not analyzed: faces and shapes per label from the stored labels, no part count.
  const auto before = info();
  EXPECT_EQ(before["parts_counted"], false);
  EXPECT_EQ(before["analysis"], "not_analyzed");
  EXPECT_EQ(label_of(before, "0")["faces"], 24);  // two boxes of 12 triangles
  EXPECT_EQ(label_of(before, "0")["shapes"], 1);
  EXPECT_FALSE(label_of(before, "0").contains("parts"));
  EXPECT_EQ(before["per_shape"][0]["faces_per_label"]["1"], 12);
  EXPECT_FALSE(before["per_shape"][0].contains("parts_per_label"));
  const auto text = run_cli("info " + q(dir / "c.psdb"), dir).out;
  EXPECT_NE(text.find("parts per label: not counted"), std::string::npos) << text;

  ASSERT_EQ(run_cli("analyze " + q(dir / "c.psdb") + " --quiet", dir).exit_code, 0);
  const auto after = info();
  EXPECT_EQ(after["parts_counted"], true);
  EXPECT_EQ(after["analysis"], "current");
  EXPECT_EQ(label_of(after, "0")["parts"], 1);  // not 2: the boxes intersect
  EXPECT_EQ(label_of(after, "1")["parts"], 1);
  EXPECT_EQ(after["per_shape"][0]["parts_per_label"]["0"], 1);
  EXPECT_EQ(after["per_shape"][0]["graph_parts"], 2);
}

// issue 14 item 2: `info` and `relations` read labels and stored results, never a mesh. With
// every vertex and face blob destroyed (a mesh read is then a StoreError, as `export` shows) they
// answer exactly as before, analyzed or not.
TEST(CliInfo, InfoAndRelationsReadNoMesh) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(
      run_cli("sample --family chairs --count 4 -o " + q(dir / "c") + " --quiet", dir).exit_code,
      0);
  auto destroy_meshes = [](const fs::path& db) {
    partsynth::store_testing::raw_sql(db.string(),
                                      "UPDATE shapes SET vertices = x'00', faces = x'00'");
  };
  for (const bool analyzed : {false, true}) {
    SCOPED_TRACE(analyzed ? "analyzed" : "not analyzed");
    const fs::path db = dir / (analyzed ? "a.psdb" : "n.psdb");
    ASSERT_EQ(run_cli("import " + q(dir / "c") + " -o " + q(db) + " --quiet", dir).exit_code, 0);
    if (analyzed) {
      ASSERT_EQ(run_cli("analyze " + q(db) + " --quiet", dir).exit_code, 0);
    }
    const auto json = run_cli("info " + q(db) + " --json --shapes", dir);
    const auto text = run_cli("info " + q(db) + " --shapes", dir);
    const auto rel = run_cli("relations " + q(db) + " --json", dir);
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_EQ(nlohmann::json::parse(json.out)["parts_counted"], analyzed);
    destroy_meshes(db);
    const std::string first =
        nlohmann::json::parse(json.out)["per_shape"][0]["name"].get<std::string>();
    const auto e =
        run_cli("export " + q(db) + " --shape " + first + " -o " + q(dir / "x.obj"), dir);
    EXPECT_EQ(e.exit_code, 4) << "the meshes are unreadable: " << e.err;
    const auto json2 = run_cli("info " + q(db) + " --json --shapes", dir);
    EXPECT_EQ(json2.exit_code, 0) << json2.err;
    EXPECT_EQ(json2.out, json.out);
    EXPECT_EQ(run_cli("info " + q(db) + " --shapes", dir).out, text.out);
    const auto rel2 = run_cli("relations " + q(db) + " --json", dir);
    EXPECT_EQ(rel2.exit_code, rel.exit_code) << rel2.err;
    EXPECT_EQ(rel2.out, rel.out);
    if (analyzed) {
      EXPECT_EQ(rel2.exit_code, 0) << rel2.err;
    }
  }
}

// `import --no-labels`: every face unlabeled although gt/*.seg is there (for `coanalyze`).
TEST(CliImport, NoLabelsImportsEveryFaceUnlabeled) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(
      run_cli("sample --family vases --count 3 -o " + q(dir / "v") + " --quiet", dir).exit_code, 0);
  auto imp =
      run_cli("import " + q(dir / "v") + " -o " + q(dir / "v.psdb") + " --no-labels --quiet", dir);
  ASSERT_EQ(imp.exit_code, 0) << imp.err;
  auto info = run_cli("info " + q(dir / "v.psdb") + " --json", dir);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["labels"].size(), 0u);
  EXPECT_GT(j["faces"].get<long>(), 0);
  EXPECT_EQ(j["unlabeled_faces"], j["faces"]);
  // Without the flag the same folder imports labeled.
  ASSERT_EQ(
      run_cli("import " + q(dir / "v") + " -o " + q(dir / "l.psdb") + " --quiet", dir).exit_code,
      0);
  EXPECT_EQ(nlohmann::json::parse(
                run_cli("info " + q(dir / "l.psdb") + " --json", dir).out)["unlabeled_faces"],
            0);
  // --no-labels with --label-names is a usage error.
  EXPECT_EQ(run_cli("import " + q(dir / "v") + " -o " + q(dir / "x.psdb") +
                        " --no-labels --label-names " + q(dir / "none.csv"),
                    dir)
                .exit_code,
            2);
}

// `import` of a folder reads and writes one shape at a time; a bad file found after many good
// ones still leaves nothing: no new database, an existing one unchanged.
TEST(CliImport, ABadShapeAfterManyGoodOnesLeavesNothing) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(
      run_cli("sample --family vases --count 40 -o " + q(dir / "v") + " --quiet", dir).exit_code,
      0);
  // A manifest listing the 40 shapes and then a truncated mesh (three batches of 16 in).
  fs::create_directories(dir / "bad");
  std::ofstream(dir / "bad" / "broken.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n";
  nlohmann::json m = nlohmann::json::parse(std::ifstream(dir / "v" / "manifest.json"));
  for (auto& s : m["shapes"]) {
    s["mesh"] = (dir / "v" / s["mesh"].get<std::string>()).string();
    s["labels"] = (dir / "v" / s["labels"].get<std::string>()).string();
  }
  m["shapes"].push_back({{"name", "broken"}, {"mesh", (dir / "bad" / "broken.off").string()}});
  std::ofstream(dir / "bad.json") << m.dump();
  const fs::path db = dir / "new.psdb";
  auto r = run_cli("import " + q(dir / "bad.json") + " -o " + q(db), dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("broken.off"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(db));
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".new.psdb.importing"), std::string::npos)
        << "temporary file left: " << e.path();
  // Into an existing database (3 shapes): unchanged.
  const fs::path existing = dir / "old.psdb";
  ASSERT_EQ(
      run_cli("sample --family chairs --count 3 -o " + q(dir / "c") + " --quiet", dir).exit_code,
      0);
  ASSERT_EQ(run_cli("import " + q(dir / "c") + " -o " + q(existing) + " --quiet", dir).exit_code,
            0);
  const auto before = run_cli("info " + q(existing) + " --json --shapes", dir).out;
  r = run_cli("import " + q(dir / "bad.json") + " -o " + q(existing), dir);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(run_cli("info " + q(existing) + " --json --shapes", dir).out, before);
  // The good shapes alone import, labels as the whole-collection reader names them.
  m["shapes"].erase(m["shapes"].size() - 1);
  std::ofstream(dir / "good.json") << m.dump();
  r = run_cli("import " + q(dir / "good.json") + " -o " + q(db) + " --json --quiet", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shapes"], 40);
  EXPECT_EQ(j["written"], 40);
  EXPECT_EQ(j["labels"], nlohmann::json({"body", "neck", "base", "handle"}));
}

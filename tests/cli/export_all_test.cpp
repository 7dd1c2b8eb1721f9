// `export --all` and `import` as a user runs them: every format reads back to an equal
// collection; GLB provenance extras; the dataset options' usage errors; STL folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "partsynth/store/database.h"
#include "run_cli.h"
#include "test_data.h"

namespace fs = std::filesystem;
using partsynth::testing::q;
using partsynth::testing::run_cli;
using partsynth::testing::scratch_dir;

namespace {

void expect_equal_databases(const fs::path& a, const fs::path& b, double tol) {
  const partsynth::Collection x = partsynth::Database::open(a).load_collection();
  const partsynth::Collection y = partsynth::Database::open(b).load_collection();
  EXPECT_EQ(x.family, y.family);
  EXPECT_EQ(x.labels.names, y.labels.names);
  EXPECT_EQ(x.labels.colors, y.labels.colors);
  ASSERT_EQ(x.shapes.size(), y.shapes.size());
  for (size_t i = 0; i < x.shapes.size(); ++i) {
    const partsynth::Shape &s = x.shapes[i], &t = y.shapes[i];
    EXPECT_EQ(s.name, t.name);
    ASSERT_EQ(s.mesh.V.rows(), t.mesh.V.rows()) << s.name;
    EXPECT_LE((s.mesh.V - t.mesh.V).cwiseAbs().maxCoeff(), tol) << s.name;
    EXPECT_EQ(s.mesh.F, t.mesh.F) << s.name;
    EXPECT_EQ(s.labels, t.labels) << s.name;
    EXPECT_EQ(s.components, t.components) << s.name;
    EXPECT_EQ(s.component_names, t.component_names) << s.name;
  }
}

/// The JSON chunk of a GLB file.
nlohmann::json glb_json(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string glb((std::istreambuf_iterator<char>(in)), {});
  uint32_t len = 0;
  std::memcpy(&len, glb.data() + 12, 4);
  return nlohmann::json::parse(glb.substr(20, len));
}

}  // namespace

TEST(CliExportAll, EveryFormatImportsBackToAnEqualCollection) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(
      run_cli("--quiet sample --family chairs --count 4 --resolution 8 -o " + q(dir / "chairs"),
              dir)
          .exit_code,
      0);
  ASSERT_EQ(
      run_cli("--quiet import " + q(dir / "chairs") + " -o " + q(dir / "a.psdb"), dir).exit_code,
      0);
  for (const char* format : {"off", "obj", "ply", "glb"}) {
    SCOPED_TRACE(format);
    const fs::path out = dir / (std::string("out-") + format);
    auto e = run_cli(
        "--quiet export " + q(dir / "a.psdb") + " --all -o " + q(out) + " --format " + format, dir);
    ASSERT_EQ(e.exit_code, 0) << e.err;
    EXPECT_NE(e.out.find("(4 shapes"), std::string::npos) << e.out;
    EXPECT_TRUE(fs::is_regular_file(out / "labels.csv"));
    EXPECT_TRUE(fs::is_regular_file(out / "gt" / "chairs_0000.seg"));
    EXPECT_TRUE(fs::is_regular_file(out / "shapes" / (std::string("chairs_0000.") + format)));
    const fs::path db = dir / (std::string("b-") + format + ".psdb");
    auto i = run_cli("--quiet import " + q(out) + " -o " + q(db), dir);
    ASSERT_EQ(i.exit_code, 0) << i.err;
    const std::string f = format;
    expect_equal_databases(dir / "a.psdb", db, f == "glb" ? 1e-6 : f == "obj" ? 1e-15 : 0.0);
    // The folder exists now: a second export needs --force.
    EXPECT_EQ(run_cli("--quiet export " + q(dir / "a.psdb") + " --all -o " + q(out), dir).exit_code,
              2);
  }
  // One shape as OFF: the .seg goes beside it.
  ASSERT_EQ(run_cli("--quiet export " + q(dir / "a.psdb") + " --shape chairs_0001 -o " +
                        q(dir / "one.off"),
                    dir)
                .exit_code,
            0);
  EXPECT_TRUE(fs::is_regular_file(dir / "one.seg"));
}

TEST(CliExportAll, GlbProvenanceExtras) {
  const fs::path dir = scratch_dir();
  ASSERT_EQ(
      run_cli("--quiet sample --family chairs --count 6 --resolution 8 -o " + q(dir / "c"), dir)
          .exit_code,
      0);
  ASSERT_EQ(run_cli("--quiet import " + q(dir / "c") + " -o " + q(dir / "c.psdb"), dir).exit_code,
            0);
  ASSERT_EQ(run_cli("--quiet analyze " + q(dir / "c.psdb"), dir).exit_code, 0);
  ASSERT_EQ(
      run_cli("--quiet export " + q(dir / "c.psdb") + " --shape chairs_0002 -o " + q(dir / "x.glb"),
              dir)
          .exit_code,
      0);
  const nlohmann::json j = glb_json(dir / "x.glb");
  const nlohmann::json& p = j["scenes"][0]["extras"]["partsynth_export"];
  EXPECT_EQ(p["partsynth_version"], "0.1.0");
  EXPECT_TRUE(std::regex_match(p["source_commit"].get<std::string>(),
                               std::regex("[0-9a-f]{40}(-dirty)?|unknown")))
      << p["source_commit"];
  EXPECT_EQ(p["database"], "c.psdb");
  EXPECT_EQ(p["shape"], "chairs_0002");
  const auto stored = partsynth::Database::open(dir / "c.psdb").meta("analysis_settings");
  ASSERT_TRUE(stored.has_value());
  EXPECT_EQ(p["database_meta"]["analysis_settings"], *stored);
  EXPECT_EQ(p["database_meta"]["family"], "chairs");
  const std::string options = p["database_meta"]["analysis_options"];
  EXPECT_NE(options.find("standardized="), std::string::npos) << options;
  EXPECT_NE(options.find("min_variance="), std::string::npos) << options;
  // --all --format glb writes the same extras into every file.
  ASSERT_EQ(
      run_cli("--quiet export " + q(dir / "c.psdb") + " --all --format glb -o " + q(dir / "all"),
              dir)
          .exit_code,
      0);
  EXPECT_EQ(glb_json(dir / "all" / "shapes" /
                     "chairs_0005.glb")["scenes"][0]["extras"]["partsynth_export"]["shape"],
            "chairs_0005");
}

TEST(CliImportFormats, OptionsOfOtherFormatsAreUsageErrors) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "in");
  for (const char* args :
       {"--format partnet --level 1 --labels x.csv", "--format shapenet --meshes m",
        "--format folder --level 2", "--format stl", "--format partnet --labels-from color",
        "--labels-from texture"}) {
    auto r = run_cli("import " + q(dir / "in") + " -o " + q(dir / "x.psdb") + " " + args, dir);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
  }
  auto r = run_cli(
      "import " + q(dir / "in") + " -o " + q(dir / "x.psdb") + " --format shapenet-part", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--meshes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.psdb"));
}

TEST(CliImportFormats, StlFolderAndColourLabels) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "stl");
  std::ofstream(dir / "stl" / "tri.stl")
      << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
         "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  auto r =
      run_cli("--quiet import " + q(dir / "stl") + " -o " + q(dir / "s.psdb") + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["faces"], 1);
  // Colour-coded labels need colours: a clear input error, no database.
  auto c = run_cli(
      "--quiet import " + q(dir / "stl") + " -o " + q(dir / "c.psdb") + " --labels-from color",
      dir);
  EXPECT_EQ(c.exit_code, 3) << c.err;
  EXPECT_NE(c.err.find("tri.stl: --labels-from color: the file has no vertex or face colours"),
            std::string::npos)
      << c.err;
  EXPECT_FALSE(fs::exists(dir / "c.psdb"));
}

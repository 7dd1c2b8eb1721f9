// `sample -o FOLDER` (io/write_sample_folder.cpp): the folder a user names, with or
// without a trailing slash, and the paths that name no folder.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "test_data.h"

namespace fs = std::filesystem;
using partsynth::testing::q;
using partsynth::testing::run_cli;
using partsynth::testing::scratch_dir;

TEST(CliSample, TrailingSlashNamesTheSameFolder) {
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "sub" / "dir");
  // (Paths under the scratch folder, spelled with the separators a user types.)
  const std::string d = dir.string() + "/";
  for (const std::string& out : {d + "chairs/", d + "more//", d + "sub/dir/../vases/"}) {
    auto r = run_cli(
        "sample --family chairs --count 2 --quiet -o " + partsynth::testing::shell_quote(out), dir);
    EXPECT_EQ(r.exit_code, 0) << out << ": " << r.err;
  }
  EXPECT_TRUE(fs::exists(dir / "chairs" / "manifest.json"));
  EXPECT_TRUE(fs::exists(dir / "more" / "manifest.json"));
  EXPECT_TRUE(fs::exists(dir / "sub" / "vases" / "manifest.json"));
  // What was written imports back (the README's `import chairs/`).
  const std::string chairs = partsynth::testing::shell_quote(d + "chairs/");
  EXPECT_EQ(
      run_cli("import " + chairs + " -o " + q(dir / "chairs.psdb") + " --quiet", dir).exit_code, 0);
  // An existing folder still needs --force, with or without the slash.
  EXPECT_EQ(run_cli("sample --family chairs --count 2 --quiet -o " + chairs, dir).exit_code, 2);
  EXPECT_EQ(
      run_cli("sample --family chairs --count 2 --quiet -o " + chairs + " --force", dir).exit_code,
      0);
  // No temporary folder is left beside it.
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".partial-"), std::string::npos) << e.path();
}

TEST(CliSample, PathsThatNameNoFolderAreUsageErrors) {
  // "." and "keep/.." name the current folder itself, not a new one (relative to the test's
  // working folder; without --force, so nothing could be replaced even if the check failed).
  const fs::path dir = scratch_dir();
  for (const char* out : {".", "./", "keep/..", ""}) {
    auto r = run_cli(
        "sample --family chairs --count 2 --quiet -o " + partsynth::testing::shell_quote(out), dir);
    EXPECT_EQ(r.exit_code, 2) << "'" << out << "': " << r.err;
    if (*out) {
      EXPECT_NE(r.err.find("names no new folder"), std::string::npos) << out << ": " << r.err;
    }
  }
}

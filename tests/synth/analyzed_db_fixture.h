#pragma once
// An analyzed database of sample chairs for the synth tests that run the built binary (each test
// runs in its own process under ctest, in parallel: the folder is unique per process and tag).
#include <unistd.h>

#include <filesystem>
#include <string>

#include "partsynth/param/analyze_database.h"
#include "partsynth/sample/generate.h"
#include "partsynth/store/database.h"

namespace partsynth::testing {

/// `count` sample chairs (seed 1) imported and analyzed into a database, once per process and tag.
inline std::filesystem::path analyzed_chairs_db(const std::string& tag, int count = 40) {
  const auto dir = std::filesystem::path(PARTSYNTH_BINARY_DIR) / "test-scratch" /
                   (tag + "-" + std::to_string(getpid()));
  const auto file = dir / "chairs.psdb";
  if (std::filesystem::exists(file)) return file;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  sample::SampleOptions o;
  o.count = count;
  const Collection c = sample::generate_collection(sample::Family::chairs, o);
  Database db = Database::create_or_open(file);
  db.put_labels(c.labels);
  for (const Shape& s : c.shapes) db.put_shape(s);
  analyze_database(db, AnalysisOptions{});
  return file;
}

}  // namespace partsynth::testing

#pragma once
/// A collection database of built-in sample chairs for tests that need real-looking shapes.
#include <filesystem>

#include "partsynth/sample/generate.h"
#include "partsynth/store/database.h"

namespace partsynth::testing {

/// `count` sample chairs (seed 1) at `resolution`, with their labels, in the database `file`
/// (created or opened).
inline Database sample_chairs_database(const std::filesystem::path& file, int count,
                                       int resolution = 8) {
  Database db = Database::create_or_open(file);
  sample::SampleOptions so;
  so.count = count;
  so.resolution = resolution;
  const Collection c = sample::generate_collection(sample::Family::chairs, so);
  db.put_labels(c.labels);
  for (const Shape& s : c.shapes) db.put_shape(s);
  return db;
}

}  // namespace partsynth::testing

// A shape whose analysis would come out NaN or infinite must not poison the database: a vertex
// beyond the coordinate range is refused when stored, and by analyze when an older database
// holds one (an input error naming the shape and the vertex); nothing unreadable is stored.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "../store/store_test_shapes.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/sample/generate.h"
#include "partsynth/store/blob_codec.h"
#include "partsynth/store/database.h"
#include "test_data.h"

namespace partsynth {
namespace {

/// `bytes` as an SQL blob literal X'…'.
std::string sql_blob(const std::string& bytes) {
  static const char* const digits = "0123456789abcdef";
  std::string out = "X'";
  for (unsigned char b : bytes) {
    out += digits[b >> 4];
    out += digits[b & 15];
  }
  return out + "'";
}

TEST(AnalyzeNonFinite, FarAwayVertexIsRefusedAndTheDatabaseStaysReadable) {
  // The probe's case: one vertex at -5e303. The database no longer stores it ...
  const auto file = testing::scratch_dir() / "poison.psdb";
  sample::SampleOptions o;
  o.count = 6;
  Collection c = sample::generate_collection(sample::Family::chairs, o);
  Shape poisoned = c.shapes[3];
  poisoned.mesh.V(0, 0) = -5e303;
  {
    Database db = Database::create_or_open(file);
    db.put_labels(c.labels);
    for (const Shape& s : c.shapes) db.put_shape(s);
    try {
      db.put_shape(poisoned);
      ADD_FAILURE() << "put_shape stored a vertex at -5e303";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), poisoned.name) << e.what();
      EXPECT_EQ(e.element(), "vertex 0") << e.what();
      EXPECT_EQ(e.problem(), "coordinate -5e+303 is outside the accepted range [-1e12, 1e12]");
    }
  }
  // ... but a database written before the range was enforced may hold it (written here with
  // SQL, content hash included, as an old import did): analyze refuses the shape before
  // computing anything from it (its bounding box would overflow).
  store_testing::raw_sql(
      file.string(), "UPDATE shapes SET vertices = " + sql_blob(encode_vertices(poisoned.mesh.V)) +
                         ", content_hash = '" + to_hex(shape_content_hash(poisoned)) +
                         "' WHERE name = '" + poisoned.name + "'");
  {
    Database db = Database::open(file);
    ASSERT_EQ(db.load_shape(poisoned.name).mesh.V(0, 0), -5e303);
    try {
      analyze_database(db, AnalysisOptions{});
      ADD_FAILURE() << "analyze accepted a shape with a vertex at -5e303";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), poisoned.name) << e.what();
      EXPECT_EQ(e.element(), "vertex 0") << e.what();
      EXPECT_NE(e.problem().find("coordinate -5e+303 is outside the accepted range"),
                std::string::npos)
          << e.what();
    }
    // Nothing half-made is recorded as the analysis.
    EXPECT_FALSE(db.meta("analysis_settings").has_value());
  }
  // Without the shape, the same database analyzes and loads (its cached graphs are readable).
  Database db = Database::open(file);
  db.remove_shape(poisoned.name);
  const AnalyzeReport r = analyze_database(db, AnalysisOptions{});
  EXPECT_EQ(r.computed + r.reused, 5);
  const CollectionAnalysis a = load_analysis(db);
  EXPECT_EQ(a.shape_names.size(), 5u);
  for (const auto& f : a.features)
    for (const auto& x : f) EXPECT_TRUE(x.array().isFinite().all());
}

}  // namespace
}  // namespace partsynth

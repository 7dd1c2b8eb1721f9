// A shape whose analysis comes out NaN or infinite must not poison the database: it is an input
// error naming the shape when it is produced, and nothing unreadable is stored.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "partsynth/core/error.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/sample/generate.h"
#include "partsynth/store/database.h"
#include "test_data.h"

namespace partsynth {
namespace {

TEST(AnalyzeNonFinite, FarAwayVertexIsRefusedAndTheDatabaseStaysReadable) {
  // The probe's case: one vertex at -5e303 (stored here directly, as an old import did).
  const auto file = testing::scratch_dir() / "poison.psdb";
  sample::SampleOptions o;
  o.count = 6;
  Collection c = sample::generate_collection(sample::Family::chairs, o);
  c.shapes[3].mesh.V(0, 0) = -5e303;
  {
    Database db = Database::create_or_open(file);
    db.put_labels(c.labels);
    for (const Shape& s : c.shapes) db.put_shape(s);
    try {
      analyze_database(db, AnalysisOptions{});
      ADD_FAILURE() << "analyze accepted a shape whose features are not finite";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), c.shapes[3].name) << e.what();
      EXPECT_NE(e.problem().find("NaN or infinite"), std::string::npos) << e.what();
    }
    // Nothing half-made is recorded as the analysis.
    EXPECT_FALSE(db.meta("analysis_settings").has_value());
  }
  // Without the shape, the same database analyzes and loads (its cached graphs are readable).
  Database db = Database::open(file);
  db.remove_shape(c.shapes[3].name);
  const AnalyzeReport r = analyze_database(db, AnalysisOptions{});
  EXPECT_EQ(r.computed + r.reused, 5);
  const CollectionAnalysis a = load_analysis(db);
  EXPECT_EQ(a.shape_names.size(), 5u);
  for (const auto& f : a.features)
    for (const auto& x : f) EXPECT_TRUE(x.allFinite());
}

}  // namespace
}  // namespace partsynth

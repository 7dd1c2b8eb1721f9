// Whether a database has a current analysis is a value (read_analysis's status), not an
// exception: not analyzed, stale after a change of the shapes, current after `analyze`.
#include "partsynth/param/analyze_database.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"
#include "partsynth/sample/generate.h"
#include "partsynth/store/database.h"
#include "test_data.h"

namespace partsynth {
namespace {

TEST(ReadAnalysis, StatusFollowsTheDatabase) {
  const auto file = testing::scratch_dir() / "status.psdb";
  sample::SampleOptions o;
  o.count = 4;
  const Collection c = sample::generate_collection(sample::Family::chairs, o);
  Database db = Database::create_or_open(file);
  db.put_labels(c.labels);
  for (const Shape& s : c.shapes) db.put_shape(s);

  StoredAnalysis none = read_analysis(db);
  EXPECT_EQ(none.status, AnalysisStatus::not_analyzed);
  EXPECT_FALSE(none.analysis.has_value());
  EXPECT_NE(none.message.find("not analyzed yet"), std::string::npos) << none.message;
  // The commands that need an analysis say so as a usage error with the same message.
  try {
    load_analysis(db);
    ADD_FAILURE() << "load_analysis of a database never analyzed";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), none.message);
  }

  analyze_database(db, AnalysisOptions{});
  StoredAnalysis current = read_analysis(db);
  EXPECT_EQ(current.status, AnalysisStatus::current);
  ASSERT_TRUE(current.analysis.has_value());
  EXPECT_EQ(current.analysis->shape_names.size(), 4u);
  EXPECT_TRUE(current.message.empty());

  db.remove_shape(c.shapes[1].name);
  StoredAnalysis stale = read_analysis(db);
  EXPECT_EQ(stale.status, AnalysisStatus::stale);
  EXPECT_FALSE(stale.analysis.has_value());
  EXPECT_NE(stale.message.find("out of date"), std::string::npos) << stale.message;
  EXPECT_THROW(load_analysis(db), UsageError);
}

}  // namespace
}  // namespace partsynth

// One shape's analysis computed elsewhere (analyze_shape on a Dask worker, docs/SCALE.md) and
// stored with store_shape_analysis: analyze_database then reuses it and fits the same relations.
#include "partsynth/param/shape_analysis.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/param/relation_json.h"
#include "sample_database.h"
#include "test_data.h"

namespace partsynth {
namespace {

Database sample_chairs_in(const std::filesystem::path& file) {
  return testing::sample_chairs_database(file, 5);
}

TEST(ShapeAnalysis, StoredResultsAreReusedAndGiveTheSameRelations) {
  const auto dir = testing::scratch_dir();
  Database db = sample_chairs_in(dir / "stored.psdb");
  Database own = sample_chairs_in(dir / "own.psdb");
  const AnalysisOptions o;
  for (const auto& row : db.list_shapes()) {
    EXPECT_FALSE(has_shape_analysis(db, row, o));
    const ShapeAnalysis a = analyze_shape(db.load_shape(row.name), o);
    const std::string blob = encode_shape_analysis(row.name, a);
    const ShapeAnalysis back = decode_shape_analysis(blob);
    ASSERT_EQ(back.features.size(), a.features.size());
    for (size_t e = 0; e < a.features.size(); ++e) EXPECT_EQ(back.features[e], a.features[e]);
    store_shape_analysis(db, row, o, blob);
    EXPECT_TRUE(has_shape_analysis(db, row, o));
  }
  const AnalyzeReport r = analyze_database(db, o);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(r.reused, 5);
  analyze_database(own, o);
  const CollectionAnalysis x = load_analysis(db), y = load_analysis(own);
  ASSERT_EQ(x.relations.size(), y.relations.size());
  const LabelSet labels = db.labels();
  for (size_t i = 0; i < x.relations.size(); ++i)
    EXPECT_EQ(relation_to_json(x.relations[i], &labels), relation_to_json(y.relations[i], &labels));
}

TEST(ShapeAnalysis, AnUnreadableResultIsRefused) {
  Database db = sample_chairs_in(testing::scratch_dir() / "bad.psdb");
  const auto row = db.list_shapes().front();
  try {
    store_shape_analysis(db, row, AnalysisOptions{}, "{\"graph\": 1}");
    ADD_FAILURE() << "an unreadable result was stored";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), row.name);
  }
  EXPECT_FALSE(has_shape_analysis(db, row, AnalysisOptions{}));
  EXPECT_THROW(decode_shape_analysis("not json"), StoreError);
}

}  // namespace
}  // namespace partsynth

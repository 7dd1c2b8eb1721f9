// The database cache of features (the thesis's feature export/import, §4.2.1).
#include <gtest/gtest.h>

#include "../../store/store_test_shapes.h"
#include "feature_meshes.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/features/feature_cache.h"
#include "partsynth/core/error.h"
#include "partsynth/sample/generate.h"
#include "partsynth/store/database.h"
#include "sample_database.h"
#include "test_data.h"

namespace partsynth {
namespace {

using namespace partsynth::testing;

Database sample_db(int count) { return sample_chairs_database(scratch_dir() / "f.psdb", count); }

TEST(FeatureCache, BlobRoundTrip) {
  FeatureOptions o;
  const FaceFeatures f = compute_shape_features(tetrahedron(), o);
  const auto g = decode_face_features(encode_face_features(f));
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->names, f.names);
  EXPECT_EQ(g->categories, f.categories);
  EXPECT_EQ(g->values, f.values);
  EXPECT_EQ(g->sc_histograms, f.sc_histograms);
  EXPECT_FALSE(decode_face_features("garbage").has_value());
  std::string cut = encode_face_features(f);
  cut.pop_back();
  EXPECT_FALSE(decode_face_features(cut).has_value());
}

TEST(FeatureCache, SecondCallComputesNothingAndEqualsTheFirst) {
  Database db = sample_db(4);
  FeatureOptions o;
  FeatureCacheReport r1, r2;
  const auto a = load_or_compute_features(db, o, nullptr, &r1);
  EXPECT_EQ(r1.computed, 4);
  EXPECT_EQ(r1.cached, 0);
  EXPECT_TRUE(r1.quantization_computed);
  const auto b = load_or_compute_features(db, o, nullptr, &r2);
  EXPECT_EQ(r2.computed, 0);
  EXPECT_EQ(r2.cached, 4);
  EXPECT_FALSE(r2.quantization_computed);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].names, b[i].names);
    EXPECT_EQ(a[i].values, b[i].values);
  }
  // Same as the uncached computation.
  const Collection c = db.load_collection();
  const auto direct = compute_collection_features(c.shapes, o);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(direct[i].values, a[i].values);
  }
}

// The database path computes and stores the shapes in batches of 64 and samples the Shape
// Context rows for the quantization as the histograms go by: across a batch boundary, with a
// sample smaller than the collection's rows, it equals the computation over the whole vector.
TEST(FeatureCache, BatchesAndTheStreamedSampleEqualTheWholeCollection) {
  Database db = sample_db(70);
  FeatureOptions o;
  o.sc_sample_rows = 777;  // fewer than the rows of 70 shapes: every k-th row is taken
  FeatureCacheReport r;
  const auto streamed = load_or_compute_features(db, o, nullptr, &r);
  EXPECT_EQ(r.computed, 70);
  const Collection c = db.load_collection();
  const auto whole = compute_collection_features(c.shapes, o);
  ASSERT_EQ(streamed.size(), whole.size());
  long rows = 0;
  for (size_t i = 0; i < whole.size(); ++i) {
    rows += whole[i].num_faces();
    EXPECT_EQ(streamed[i].values, whole[i].values) << c.shapes[i].name;
    EXPECT_EQ(streamed[i].sc_histograms.size(), 0) << "histograms are not kept";
  }
  ASSERT_GT(rows, 777);
  // Read back from the cache (centers stored, histograms decoded shape by shape): the same.
  const auto cached = load_or_compute_features(db, o, nullptr, &r);
  EXPECT_EQ(r.cached, 70);
  EXPECT_FALSE(r.quantization_computed);
  for (size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(cached[i].values, whole[i].values) << i;
}

// A run that fails part-way (here: shape 66's stored vertices are cut short, so the second
// batch cannot be loaded) keeps the batches it finished: the rerun computes only the rest.
TEST(FeatureCache, AFailedRunKeepsItsFinishedBatches) {
  Database db = sample_db(70);
  const std::string name = db.list_shapes()[66].name;
  const Shape good = db.load_shape(name);
  store_testing::raw_sql(
      db.path().string(),
      "UPDATE shapes SET vertices = substr(vertices, 1, 40) WHERE name = '" + name + "'");
  EXPECT_THROW(load_or_compute_features(db, FeatureOptions{}), StoreError);
  db.remove_shape(name);  // (put_shape would read the broken row to compare)
  db.put_shape(good);     // now the last shape: still in the second batch
  FeatureCacheReport r;
  load_or_compute_features(db, FeatureOptions{}, nullptr, &r);
  EXPECT_EQ(r.cached, 64);
  EXPECT_EQ(r.computed, 6);
}

TEST(FeatureCache, ChangedShapeOrSettingsAreRecomputed) {
  Database db = sample_db(3);
  FeatureOptions o;
  load_or_compute_features(db, o);
  Shape s = db.load_shape(db.list_shapes()[1].name);
  s.mesh.V *= 2.0;
  db.put_shape(s);
  FeatureCacheReport r;
  load_or_compute_features(db, o, nullptr, &r);
  EXPECT_EQ(r.computed, 1);
  EXPECT_EQ(r.cached, 2);
  EXPECT_TRUE(r.quantization_computed);  // the collection changed
  FeatureOptions p = o;
  p.sdf_rays = 9;  // a setting that changes the values
  load_or_compute_features(db, p, nullptr, &r);
  EXPECT_EQ(r.computed, 3);
  EXPECT_EQ(r.cached, 0);
  p.weights["cf"] = 0;  // a subset of what was computed with every feature on: read
  const auto f = load_or_compute_features(db, p, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(f[0].column("cf"), -1);
  // Non-zero weight changes do not invalidate.
  p.weights["agd"] = 3;
  load_or_compute_features(db, p, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
}

TEST(FeatureCache, SubsetsAreReadFromAFullEntry) {
  Database db = sample_db(3);
  FeatureOptions sub;  // the co-analysis default: gc and cf off
  sub.weights = {{"gc", 0}, {"cf", 0}};
  FeatureCacheReport r;
  // A subset without an expensive feature off is computed with every feature and stored so ...
  const auto first = load_or_compute_features(db, sub, nullptr, &r);
  EXPECT_EQ(r.computed, 3);
  const Collection c = db.load_collection();
  const auto direct_sub = compute_collection_features(c.shapes, sub);
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].names, (std::vector<std::string>{"agd", "sdf", "sc", "normal", "base"}));
    EXPECT_EQ(first[i].values, direct_sub[i].values) << i;
  }
  // ... that a full computation then reads it ...
  load_or_compute_features(db, FeatureOptions{}, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(r.cached, 3);
  // Another subset is read from the full entry, equal to computing it directly.
  FeatureOptions other;
  other.weights = {{"agd", 0}, {"sc", 0}, {"base", 0}};
  const auto read = load_or_compute_features(db, other, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(r.cached, 3);
  const auto direct = compute_collection_features(c.shapes, other);
  for (size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].names, (std::vector<std::string>{"gc", "cf", "sdf", "normal"}));
    EXPECT_EQ(read[i].values, direct[i].values) << i;
  }
  // With the Shape Context among the columns: its quantization over the read histograms equals
  // the direct computation too.
  FeatureOptions with_sc;
  with_sc.weights = {{"gc", 0}};
  const auto read_sc = load_or_compute_features(db, with_sc, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
  const auto direct_sc = compute_collection_features(c.shapes, with_sc);
  for (size_t i = 0; i < read_sc.size(); ++i)
    EXPECT_EQ(read_sc[i].values, direct_sc[i].values) << i;
}

TEST(FeatureCache, ASubsetWithoutAnExpensiveFeatureIsComputedAlone) {
  // The AGD off (64 Dijkstras a shape): only the asked columns are computed, under their own
  // settings, so a full computation afterwards finds nothing to read.
  Database db = sample_db(3);
  FeatureOptions no_agd;
  no_agd.weights = {{"agd", 0}};
  FeatureCacheReport r;
  const auto read = load_or_compute_features(db, no_agd, nullptr, &r);
  EXPECT_EQ(r.computed, 3);
  EXPECT_EQ(read[0].names, (std::vector<std::string>{"gc", "cf", "sdf", "sc", "normal", "base"}));
  load_or_compute_features(db, FeatureOptions{}, nullptr, &r);
  EXPECT_EQ(r.computed, 3);
  load_or_compute_features(db, no_agd, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
}

TEST(FeatureCache, RelabelingKeepsTheFeatures) {
  Database db = sample_db(3);
  FeatureOptions o;
  const auto before = load_or_compute_features(db, o);
  // What coanalyze / label painting do: new labels on the same mesh.
  Shape s = db.load_shape(db.list_shapes()[2].name);
  s.labels.setConstant(-1);
  ASSERT_TRUE(db.put_shape(s));
  FeatureCacheReport r;
  const auto after = load_or_compute_features(db, o, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(r.cached, 3);
  EXPECT_FALSE(r.quantization_computed);
  ASSERT_EQ(after.size(), before.size());
  for (size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i].values, before[i].values);
  }
}

}  // namespace
}  // namespace partsynth

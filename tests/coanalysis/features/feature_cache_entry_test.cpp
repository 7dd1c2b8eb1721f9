// One shape's feature-cache entry computed elsewhere (on a Dask worker, docs/SCALE.md) and
// stored with store_computed_features: load_or_compute_features then reads it, computes nothing,
// and returns what it would have computed itself.
#include "partsynth/coanalysis/features/feature_cache_entry.h"

#include <gtest/gtest.h>

#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/core/error.h"
#include "sample_database.h"
#include "test_data.h"

namespace partsynth {
namespace {

using testing::sample_chairs_database;

TEST(FeatureCacheEntry, TheCoanalysisDefaultIsComputedWithEveryFeature) {
  // gc and cf off (inexpensive): computed with all seven, the full entry serving any subset.
  EXPECT_EQ(feature_options_to_compute(coanalysis_feature_options()).enabled_names(),
            feature_names());
  FeatureOptions no_sdf;
  no_sdf.weights = {{"sdf", 0}};  // an expensive feature off: computed as asked
  EXPECT_EQ(feature_options_to_compute(no_sdf).enabled_names(), no_sdf.enabled_names());
  FeatureOptions weighted;
  weighted.weights = {{"agd", 2}};  // every feature on already
  EXPECT_EQ(feature_settings_hash(feature_options_to_compute(weighted)),
            feature_settings_hash(weighted));
}

TEST(FeatureCacheEntry, StoredEntriesAreReadAndEqualTheStagesOwn) {
  const auto dir = testing::scratch_dir();
  Database db = sample_chairs_database(dir / "stored.psdb", 3);
  const FeatureOptions o = coanalysis_feature_options();
  const FeatureOptions computed = feature_options_to_compute(o);
  for (const auto& row : db.list_shapes()) {
    const std::string geometry = db.geometry_hash(row.name);
    EXPECT_FALSE(read_cached_features(db, row.name, geometry, row.num_faces, o));
    PreparationReport prep;
    const FaceFeatures f = compute_shape_features(db.load_shape(row.name).mesh, computed, &prep);
    store_computed_features(db, row.name, geometry, row.num_faces, o, f, prep);
    const auto read = read_cached_features(db, row.name, geometry, row.num_faces, o);
    ASSERT_TRUE(read);
    EXPECT_EQ(read->names, o.enabled_names());
  }
  FeatureCacheReport r;
  const auto stored = load_or_compute_features(db, o, nullptr, &r);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(r.cached, 3);
  Database own = sample_chairs_database(dir / "own.psdb", 3);
  FeatureCacheReport r2;
  const auto computed_here = load_or_compute_features(own, o, nullptr, &r2);
  EXPECT_EQ(r2.computed, 3);
  ASSERT_EQ(stored.size(), computed_here.size());
  for (size_t i = 0; i < stored.size(); ++i) {
    EXPECT_EQ(stored[i].names, computed_here[i].names);
    EXPECT_EQ(stored[i].values, computed_here[i].values) << i;
    EXPECT_EQ(r.preparation[i].components_before, r2.preparation[i].components_before);
  }
}

TEST(FeatureCacheEntry, AnEntryThatDoesNotFitIsRefusedAndNotStored) {
  Database db = sample_chairs_database(testing::scratch_dir() / "bad.psdb", 1);
  const auto row = db.list_shapes().front();
  const std::string geometry = db.geometry_hash(row.name);
  const FeatureOptions o = coanalysis_feature_options();
  PreparationReport prep;
  const Shape shape = db.load_shape(row.name);
  // Computed with the options as given, not with every feature: the columns do not fit.
  const FaceFeatures subset = compute_shape_features(shape.mesh, o, &prep);
  EXPECT_THROW(store_computed_features(db, row.name, geometry, row.num_faces, o, subset, prep),
               InputError);
  FaceFeatures rows = compute_shape_features(shape.mesh, feature_options_to_compute(o), &prep);
  rows.values.conservativeResize(rows.values.rows() - 1, Eigen::NoChange);
  try {
    store_computed_features(db, row.name, geometry, row.num_faces, o, rows, prep);
    ADD_FAILURE() << "a short entry was stored";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), row.name);
  }
  EXPECT_FALSE(read_cached_features(db, row.name, geometry, row.num_faces, o));
}

}  // namespace
}  // namespace partsynth

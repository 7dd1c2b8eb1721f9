// One shape's segmentation computed elsewhere (segment_shape_for_key on a Dask worker,
// docs/SCALE.md) and stored with store_segmentation: segment_database then reuses it.
#include <gtest/gtest.h>

#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/coanalysis/segmentation/segmentation_store.h"
#include "partsynth/core/error.h"
#include "segmentation_test_meshes.h"
#include "test_data.h"

namespace partsynth {
namespace {

TEST(SegmentationEntry, StoredSegmentationsAreReusedAsSegmentDatabaseWouldMakeThem) {
  const auto dir = testing::scratch_dir();
  Database db = Database::create_or_open(dir / "stored.psdb");
  Database own = Database::create_or_open(dir / "own.psdb");
  const Shape a = testing::folded_sheet(8, 6);
  db.put_shape(a);
  own.put_shape(a);
  const SegmentationKey key{"auto", 3};
  const auto algorithm = make_segmentation_algorithm(key.method);
  const auto row = db.list_shapes().front();
  EXPECT_FALSE(has_segmentation(db, row, key));
  std::string note = "stale";
  const std::vector<int> seg = segment_shape_for_key(db.load_shape(a.name), key, *algorithm, &note);
  EXPECT_EQ(note, "");
  store_segmentation(db, row, key, seg);
  EXPECT_TRUE(has_segmentation(db, row, key));
  EXPECT_FALSE(has_segmentation(db, row, SegmentationKey{"auto", 4}));
  const auto r = segment_database(db, key);
  EXPECT_EQ(r.computed, 0);
  EXPECT_EQ(r.reused, 1);
  segment_database(own, key);
  EXPECT_EQ(load_segmentations(db, key), load_segmentations(own, key));
}

TEST(SegmentationEntry, CountsAboveTheFacesAreReducedAndBadIdsRefused) {
  Database db = Database::create_or_open(testing::scratch_dir() / "c.psdb");
  const Shape a = testing::folded_sheet(2, 2);
  db.put_shape(a);
  const auto row = db.list_shapes().front();
  const SegmentationKey key{"ncuts", a.num_faces() + 5};
  std::string note;
  const auto seg = segment_shape_for_key(a, key, *make_segmentation_algorithm("ncuts"), &note);
  EXPECT_EQ(seg.size(), static_cast<size_t>(a.num_faces()));
  EXPECT_NE(note.find("segments requested, the mesh has"), std::string::npos) << note;
  EXPECT_THROW(store_segmentation(db, row, key, std::vector<int>(3, 0)), InputError);
  std::vector<int> negative(static_cast<size_t>(a.num_faces()), 0);
  negative[1] = -1;
  EXPECT_THROW(store_segmentation(db, row, key, negative), InputError);
  EXPECT_FALSE(has_segmentation(db, row, key));
  EXPECT_THROW(store_segmentation(db, row, SegmentationKey{"nope", 2}, seg), UsageError);
}

}  // namespace
}  // namespace partsynth

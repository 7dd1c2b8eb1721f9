// Stored segmentations: segment_database computes once, reuses while valid, recomputes stale ones.
#include "partsynth/coanalysis/segmentation/segmentation_store.h"

#include <set>

#include <gtest/gtest.h>

#include "partsynth/core/error.h"
#include "segmentation_test_meshes.h"
#include "test_data.h"

namespace partsynth {
namespace {

using testing::box_mesh;
using testing::folded_sheet;
using testing::shape_of;

TEST(SegmentationStore, SegmentsOnceReusesAndDetectsChanges) {
  const auto dir = testing::scratch_dir();
  Database db = Database::create_or_open(dir / "c.psdb");
  Shape a = folded_sheet(8, 6);
  Shape b = shape_of({box_mesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)),
                      box_mesh(Eigen::Vector3d(4, 0, 0), Eigen::Vector3d(1, 1, 1))});
  b.labels.setConstant(-1);
  db.put_shape(a);
  db.put_shape(b);
  EXPECT_FALSE(current_segmentation(db));
  EXPECT_THROW(load_segmentations(db), UsageError);

  const SegmentationKey key{"ncuts", 2};
  const auto first = segment_database(db, key);
  EXPECT_EQ(first.computed, 2);
  EXPECT_EQ(first.reused, 0);
  ASSERT_TRUE(current_segmentation(db));
  EXPECT_EQ(current_segmentation(db)->text(), "ncuts:2");
  const auto segs = load_segmentations(db);
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_EQ(static_cast<int>(segs[0].size()), a.num_faces());
  EXPECT_EQ(std::set<int>(segs[0].begin(), segs[0].end()).size(), 2u);

  const auto again = segment_database(db, key);
  EXPECT_EQ(again.computed, 0);
  EXPECT_EQ(again.reused, 2);

  // Another count is another result; a changed shape is recomputed.
  EXPECT_FALSE(load_segmentation(db, db.list_shapes()[0], SegmentationKey{"ncuts", 3}));
  a.mesh.V(0, 2) += 0.01;
  db.put_shape(a);
  EXPECT_THROW(load_segmentations(db, key), UsageError);
  const auto third = segment_database(db, key);
  EXPECT_EQ(third.computed, 1);
  EXPECT_EQ(third.reused, 1);
  EXPECT_EQ(load_segmentations(db, key).size(), 2u);

  // Requests above the face count are reduced (and noted); unknown methods are usage errors.
  const auto big = segment_database(db, SegmentationKey{"ncuts", 30});
  EXPECT_FALSE(big.notes.empty());
  EXPECT_THROW(segment_database(db, SegmentationKey{"nope", 2}), UsageError);
}

TEST(SegmentationStore, RelabelingKeepsGeometricSegmentationsOnly) {
  const auto dir = testing::scratch_dir();
  Database db = Database::create_or_open(dir / "r.psdb");
  db.put_labels([] {
    LabelSet l;
    l.add("a");
    l.add("b");
    return l;
  }());
  Shape a = folded_sheet(8, 6);
  a.labels.setZero();
  db.put_shape(a);
  const SegmentationKey ncuts{"ncuts", 2}, labels{"labels", 0};
  segment_database(db, ncuts);
  const std::string geometry = db.geometry_hash(a.name);
  // Relabel (what coanalyze and label painting do): the mesh is unchanged.
  a.labels.tail(a.num_faces() / 2).setOnes();
  db.put_shape(a);
  EXPECT_EQ(db.geometry_hash(a.name), geometry);
  EXPECT_EQ(segment_database(db, ncuts).reused, 1);  // ncuts reads only the mesh
  // (The store keeps one segmentation per shape: the last one computed.)
  segment_database(db, labels);
  a.labels.head(2).setOnes();
  db.put_shape(a);
  EXPECT_THROW(load_segmentations(db, labels), UsageError);  // "labels" read the labels
  EXPECT_EQ(segment_database(db, labels).computed, 1);
  segment_database(db, ncuts);
  // Moving a vertex changes the geometry hash.
  a.mesh.V(0, 0) += 0.5;
  db.put_shape(a);
  EXPECT_NE(db.geometry_hash(a.name), geometry);
  EXPECT_EQ(segment_database(db, ncuts).computed, 1);
  EXPECT_THROW(db.geometry_hash("missing"), UsageError);
}

TEST(SegmentationStore, KeyTextRoundTrips) {
  EXPECT_EQ(SegmentationKey::parse("ncuts:8").n_segments, 8);
  EXPECT_EQ(SegmentationKey::parse("ncuts-recursive:auto").n_segments, 0);
  EXPECT_EQ(SegmentationKey::parse("labels:auto").text(), "labels:auto");
  EXPECT_THROW(SegmentationKey::parse("ncuts"), UsageError);
  EXPECT_THROW(SegmentationKey::parse("ncuts:0"), UsageError);
  EXPECT_THROW(SegmentationKey::parse("ncuts:x"), UsageError);
}

}  // namespace
}  // namespace partsynth

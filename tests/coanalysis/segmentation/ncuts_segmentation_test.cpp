// Individual segmentation algorithms (thesis §4.2.2): exact results on tiny meshes, robustness.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "partsynth/coanalysis/segmentation/ncuts_segmentation.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/core/error.h"
#include "segmentation_test_meshes.h"

namespace partsynth {
namespace {

using testing::box_mesh;
using testing::folded_sheet;
using testing::shape_of;

int count_segments(const std::vector<int>& s) {
  return static_cast<int>(std::set<int>(s.begin(), s.end()).size());
}

void expect_valid(const Shape& shape, const std::vector<int>& seg, int expected_count) {
  ASSERT_EQ(static_cast<int>(seg.size()), shape.num_faces());
  EXPECT_EQ(count_segments(seg), expected_count);
  EXPECT_EQ(*std::min_element(seg.begin(), seg.end()), 0);
  EXPECT_EQ(*std::max_element(seg.begin(), seg.end()), expected_count - 1);
}

TEST(NCuts, RegistryListsTheThesisOptions) {
  const auto names = segmentation_algorithm_names();
  for (const char* n : {"ncuts", "ncuts-recursive", "labels", "labels-split", "components"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_EQ(make_segmentation_algorithm(n)->name(), n);
  }
  EXPECT_THROW(make_segmentation_algorithm("nope"), UsageError);
}

TEST(NCuts, FoldedSheetSplitsAlongTheConcaveCrease) {
  const Shape s = folded_sheet(12, 10);
  const int floor_faces = 2 * 12 * 10;
  for (const char* method : {"ncuts", "ncuts-recursive"}) {
    const auto seg = make_segmentation_algorithm(method)->segment(s, 2);
    expect_valid(s, seg, 2);
    for (int f = 0; f < s.num_faces(); ++f) {
      EXPECT_EQ(seg[f], seg[0] == 0 ? (f < floor_faces ? 0 : 1) : (f < floor_faces ? 1 : 0))
          << method << " face " << f;
    }
  }
}

TEST(NCuts, LargeSheetUsesTheSparseSolver) {
  const Shape s = folded_sheet(40, 30);  // 4800 faces > the dense limit
  const auto seg = make_segmentation_algorithm("ncuts")->segment(s, 2);
  expect_valid(s, seg, 2);
  const int floor_faces = 2 * 40 * 30;
  int wrong = 0;
  for (int f = 0; f < s.num_faces(); ++f) wrong += (seg[f] == seg[0]) != (f < floor_faces);
  EXPECT_EQ(wrong, 0);
}

TEST(NCuts, EveryComponentGetsASegment) {
  const Shape s = shape_of({box_mesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)),
                            box_mesh(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(1, 2, 1)),
                            box_mesh(Eigen::Vector3d(9, 0, 0), Eigen::Vector3d(1, 1, 1))});
  for (const char* method : {"ncuts", "ncuts-recursive"}) {
    const auto algo = make_segmentation_algorithm(method);
    const auto one = algo->segment(s, 1);
    expect_valid(s, one, 3);  // more components than requested: one segment each
    for (int f = 0; f < s.num_faces(); ++f) EXPECT_EQ(one[f], one[12 * (f / 12)]) << method;
    const auto five = algo->segment(s, 5);
    expect_valid(s, five, 5);
    // Segments never span components.
    for (int f = 0; f < s.num_faces(); ++f)
      for (int g = 0; g < s.num_faces(); ++g) {
        if (five[f] == five[g]) {
          EXPECT_EQ(f / 12, g / 12) << method;
        }
      }
  }
}

TEST(NCuts, CountEdgeCases) {
  const Shape s = shape_of({box_mesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1))});
  for (const char* method : {"ncuts", "ncuts-recursive"}) {
    const auto algo = make_segmentation_algorithm(method);
    EXPECT_THROW(algo->segment(s, 0), PreconditionError);
    EXPECT_THROW(algo->segment(s, -3), PreconditionError);
    EXPECT_THROW(algo->segment(s, 13), UsageError);
    expect_valid(s, algo->segment(s, 12), 12);
    expect_valid(s, algo->segment(s, 1), 1);
    expect_valid(s, algo->segment(s, 6), 6);
    Shape one = s;
    one.mesh.F.conservativeResize(1, 3);
    one.labels.conservativeResize(1);
    one.components.conservativeResize(1);
    expect_valid(one, algo->segment(one, 1), 1);
    EXPECT_THROW(algo->segment(one, 2), UsageError);
    Shape empty = one;
    empty.mesh.F.resize(0, 3);
    empty.labels.resize(0);
    empty.components.resize(0);
    EXPECT_THROW(algo->segment(empty, 1), PreconditionError);
  }
}

TEST(NCuts, DegenerateAndNonManifoldMeshesGiveValidSegments) {
  Shape s = folded_sheet(6, 5);
  // Collapse a few faces to zero area and add a non-manifold fin on an interior edge.
  s.mesh.V.row(s.mesh.F(3, 1)) = s.mesh.V.row(s.mesh.F(3, 0));
  const int nv = s.mesh.num_vertices();
  s.mesh.V.conservativeResize(nv + 1, 3);
  s.mesh.V.row(nv) << 0.3, 0.3, -0.5;
  const int nf = s.num_faces();
  s.mesh.F.conservativeResize(nf + 1, 3);
  s.mesh.F.row(nf) << s.mesh.F(10, 0), s.mesh.F(10, 1), nv;
  s.labels.conservativeResize(nf + 1);
  s.labels[nf] = -1;
  s.components.conservativeResize(nf + 1);
  s.components[nf] = 0;
  for (const char* method : {"ncuts", "ncuts-recursive"})
    for (int n : {1, 2, 3, 7})
      expect_valid(s, make_segmentation_algorithm(method)->segment(s, n), n);
}

TEST(LabelSegmentations, LabelsSplitAndComponents) {
  Shape s = shape_of({box_mesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)),
                      box_mesh(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(1, 1, 1)),
                      box_mesh(Eigen::Vector3d(9, 0, 0), Eigen::Vector3d(1, 1, 1))});
  s.labels.segment(0, 12).setConstant(4);
  s.labels.segment(12, 12).setConstant(7);
  s.labels.segment(24, 12).setConstant(4);  // same label, disconnected from the first box
  // "labels" keeps the label identity: id = label + 1 (not renumbered by first appearance).
  const auto labels = make_segmentation_algorithm("labels")->segment(s, 99);
  ASSERT_EQ(static_cast<int>(labels.size()), s.num_faces());
  EXPECT_EQ(count_segments(labels), 2);
  EXPECT_EQ(labels[0], 5);
  EXPECT_EQ(labels[12], 8);
  EXPECT_EQ(labels[24], 5);
  const auto split = make_segmentation_algorithm("labels-split")->segment(s, 1);
  expect_valid(s, split, 3);
  const auto comps = make_segmentation_algorithm("components")->segment(s, 1);
  expect_valid(s, comps, 3);
  EXPECT_EQ(comps[13], 1);
  Shape unlabeled = s;
  unlabeled.labels.setConstant(-1);
  EXPECT_THROW(make_segmentation_algorithm("labels")->segment(unlabeled, 2), UsageError);
  EXPECT_THROW(make_segmentation_algorithm("labels-split")->segment(unlabeled, 2), UsageError);
}

}  // namespace
}  // namespace partsynth

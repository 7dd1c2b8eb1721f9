// "auto" segmentation and the pieces it starts from: exact results on tiny meshes built in code —
// a polygon soup segments like the welded solid, tiny components join their host, and a crowd of
// equal crumbs is grouped by proximity.
#include <set>

#include <gtest/gtest.h>

#include "partsynth/coanalysis/segmentation/auto_segmentation.h"
#include "partsynth/coanalysis/segmentation/group_pieces.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/core/error.h"
#include "segmentation_test_meshes.h"

namespace partsynth {
namespace {

using testing::box_mesh;
using testing::folded_sheet;
using testing::shape_of;

int auto_segment_count(const std::vector<int>& s) {
  return static_cast<int>(std::set<int>(s.begin(), s.end()).size());
}

/// Every face with its own three vertices (an unwelded soup, as repository files store it), and
/// one component per face.
Shape unwelded_soup_of(const Shape& s) {
  Shape out = s;
  const int nf = s.num_faces();
  out.mesh.V.resize(3 * nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      out.mesh.V.row(3 * f + k) = s.mesh.V.row(s.mesh.F(f, k));
      out.mesh.F(f, k) = 3 * f + k;
    }
  for (int f = 0; f < nf; ++f) out.components[f] = f;
  return out;
}

TEST(AutoSegmentation, IsRegisteredAndValidatesTheCount) {
  const auto algo = make_segmentation_algorithm("auto");
  EXPECT_EQ(algo->name(), "auto");
  EXPECT_TRUE(algo->reads_geometry_only());
  const Shape s = shape_of({box_mesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1))});
  EXPECT_THROW(algo->segment(s, 0), PreconditionError);
  EXPECT_THROW(algo->segment(s, 13), UsageError);
}

TEST(AutoSegmentation, ASoupSegmentsLikeTheWeldedSheet) {
  const Shape welded = folded_sheet(12, 10);
  const Shape soup = unwelded_soup_of(welded);
  const int floor_faces = 2 * 12 * 10;
  // On the soup every face is a component: ncuts can only give one segment per face.
  EXPECT_EQ(auto_segment_count(make_segmentation_algorithm("ncuts")->segment(soup, 2)),
            soup.num_faces());
  const auto seg = make_segmentation_algorithm("auto")->segment(soup, 2);
  ASSERT_EQ(static_cast<int>(seg.size()), soup.num_faces());
  EXPECT_EQ(auto_segment_count(seg), 2);
  for (int f = 0; f < soup.num_faces(); ++f)
    EXPECT_EQ(seg[f] == seg[0], f < floor_faces) << "face " << f;
}

TEST(AutoSegmentation, TinyComponentsJoinTheirHostAndPiecesAreSegments) {
  // Three boxes, and a bolt (0.2 % of the area) sitting on the first.
  const Shape s =
      shape_of({box_mesh(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1)),
                box_mesh(Eigen::Vector3d(5, 0, 0), Eigen::Vector3d(1, 2, 1)),
                box_mesh(Eigen::Vector3d(9, 0, 0), Eigen::Vector3d(1, 1, 1)),
                box_mesh(Eigen::Vector3d(0, 0, 1.05), Eigen::Vector3d(0.05, 0.05, 0.05))});
  const auto algo = make_segmentation_algorithm("auto");
  const auto one = algo->segment(s, 1);
  EXPECT_EQ(auto_segment_count(one), 3);
  for (int f = 36; f < 48; ++f) EXPECT_EQ(one[f], one[0]) << "bolt face " << f;
  for (int f = 0; f < 36; ++f) EXPECT_EQ(one[f], one[12 * (f / 12)]) << "face " << f;
  EXPECT_NE(one[0], one[12]);
  EXPECT_NE(one[12], one[24]);
  // A budget of 4: the extra segment goes to the largest box (40 of 88 area units), which ncuts
  // halves; the bolt still follows the box it sits on.
  const auto four = algo->segment(s, 4);
  EXPECT_EQ(auto_segment_count(four), 4);
  std::set<int> big(four.begin() + 12, four.begin() + 24);
  EXPECT_EQ(big.size(), 2u);
  for (int f = 36; f < 48; ++f) EXPECT_EQ(four[f], four[0]) << "bolt face " << f;
}

TEST(GroupPieces, EqualCrumbsAreGroupedByProximity) {
  // Two rows of 10 equal boxes (nothing is small enough to absorb): gaps of 0.1 inside a row,
  // 3 between the rows. Grouped down to two pieces, the pieces are the rows.
  std::vector<Mesh> boxes;
  for (int row = 0; row < 2; ++row)
    for (int i = 0; i < 10; ++i)
      boxes.push_back(box_mesh(Eigen::Vector3d(2.1 * i, 5.0 * row, 0), Eigen::Vector3d(1, 1, 1)));
  const Shape s = shape_of(boxes);
  const PreparedShape p = prepare_shape(s.mesh);
  ASSERT_EQ(p.num_parts, 20);
  const Pieces all = group_pieces(p, 32);
  EXPECT_EQ(all.count, 20);
  EXPECT_EQ(all.grouped, 0);
  const Pieces two = group_pieces(p, 2);
  EXPECT_EQ(two.count, 2);
  EXPECT_EQ(two.grouped, 18);
  for (int f = 0; f < p.mesh.num_faces(); ++f) {
    const int row = p.original_face[f] / 120;
    EXPECT_EQ(two.piece[static_cast<size_t>(f)], row) << "face " << f;
  }
  EXPECT_EQ(two.faces[0], 120);
  EXPECT_NEAR(two.area[0], two.area[1], 1e-9);
  // Through the algorithm: with max_pieces 2 and a budget of 2, one segment per row.
  AutoSegmentationOptions o;
  o.max_pieces = 2;
  const auto seg = make_auto_segmentation(o)->segment(s, 2);
  EXPECT_EQ(auto_segment_count(seg), 2);
  for (int f = 0; f < s.num_faces(); ++f) EXPECT_EQ(seg[f] == seg[0], f < 120) << "face " << f;
}

}  // namespace
}  // namespace partsynth

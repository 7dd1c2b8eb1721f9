// PSB segmentation measures (Chen et al. 2009) with numbers computed by hand on a cube.
#include "partsynth/coanalysis/evaluation/segmentation_metrics.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "partsynth/coanalysis/evaluation/psb_reader.h"
#include "partsynth/core/error.h"
#include "segmentation_test_meshes.h"
#include "test_data.h"

namespace partsynth {
namespace {

using testing::box_mesh;

// Cube faces: 0,1 −z; 2,3 +z; 4,5 −y; 6,7 +y; 8,9 −x; 10,11 +x. All of area 2.
const Mesh& cube() {
  static const Mesh m = box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1));
  return m;
}

TEST(SegmentationMetrics, IdenticalSegmentationsScoreZero) {
  const std::vector<int> a = {0, 0, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3};
  std::vector<int> relabeled = a;
  for (int& x : relabeled) x = 7 - x;  // other ids, same partition
  const SegmentationScores s = compare_segmentations(cube(), a, relabeled);
  EXPECT_EQ(s.rand_index, 0.0);
  EXPECT_EQ(s.hamming, 0.0);
  EXPECT_EQ(s.hamming_rm, 0.0);
  EXPECT_EQ(s.hamming_rf, 0.0);
  EXPECT_EQ(s.cut_discrepancy, 0.0);
  EXPECT_TRUE(s.cut_discrepancy_defined);
  EXPECT_EQ(s.gce, 0.0);
  EXPECT_EQ(s.lce, 0.0);
}

TEST(SegmentationMetrics, TwoVersusThreeSegmentsByHand) {
  // a: 6 | 6 faces; b splits a's second segment into 3 | 3.
  const std::vector<int> a = {0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1};
  const std::vector<int> b = {0, 0, 0, 0, 0, 0, 1, 1, 1, 2, 2, 2};
  const SegmentationScores s = compare_segmentations(cube(), a, b);
  // Pairs: C(6,2)+C(6,2) = 30 in a, 15+3+3 = 21 in b, 21 in both: (30 + 21 − 42) / 66.
  EXPECT_NEAR(s.rand_index, 9.0 / 66.0, 1e-15);
  // b is a refinement of a: GCE = LCE = 0.
  EXPECT_NEAR(s.gce, 0.0, 1e-15);
  EXPECT_NEAR(s.lce, 0.0, 1e-15);
  // Every segment of b lies inside one of a: Rm = 0; a's second segment loses half: Rf = 6/24.
  EXPECT_NEAR(s.hamming_rm, 0.0, 1e-15);
  EXPECT_NEAR(s.hamming_rf, 0.25, 1e-15);
  EXPECT_NEAR(s.hamming, 0.125, 1e-15);
  // Swapping the roles swaps Rm and Rf; RI and the consistency errors are symmetric.
  const SegmentationScores t = compare_segmentations(cube(), b, a);
  EXPECT_NEAR(t.hamming_rm, 0.25, 1e-15);
  EXPECT_NEAR(t.hamming_rf, 0.0, 1e-15);
  EXPECT_NEAR(t.rand_index, s.rand_index, 1e-15);
}

TEST(SegmentationMetrics, ConsistencyErrorOfCrossingSegmentations) {
  // a = {−z,+z,−y,+y} | {−x,+x}; b = {−z,+z,−x,+x} | {−y,+y}: neither refines the other.
  const std::vector<int> a = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<int> b = {0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0};
  const SegmentationScores s = compare_segmentations(cube(), a, b);
  // n = [[4,4],[4,0]]: E(a,b) = 4·(1−4/8)+4·(1−4/8)+4·0 = 4; E(b,a) = 4·(1−4/8)+4·0+4·(1−4/8) = 4.
  EXPECT_NEAR(s.gce, 4.0 / 12.0, 1e-15);
  // Per cell min: (0,0): min(.5,.5)=.5 ·4; (0,1): min(.5, 0)·4 = 0; (1,0): min(0,.5)·4 = 0.
  EXPECT_NEAR(s.lce, 2.0 / 12.0, 1e-15);
  // Pairs: a 28+6 = 34, b 28+6 = 34, both 6+6+6 = 18: (68 − 36) / 66.
  EXPECT_NEAR(s.rand_index, 32.0 / 66.0, 1e-15);
}

TEST(SegmentationMetrics, CutDiscrepancyOfOppositeFaces) {
  // a cuts around the −z face (vertices 0–3), b around +z (4–7): every cut vertex is one cube
  // edge (length 2) from the other cut; the mean vertex radius is √3.
  const std::vector<int> a = {1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const std::vector<int> b = {0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0};
  const SegmentationScores s = compare_segmentations(cube(), a, b);
  EXPECT_NEAR(s.cut_discrepancy, 2.0 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(s.cut_discrepancy_defined);
  // One side without cuts: undefined, and left out of averages.
  const std::vector<int> none(12, 0);
  EXPECT_FALSE(compare_segmentations(cube(), none, b).cut_discrepancy_defined);
  const SegmentationScores avg = average_scores(cube(), a, {b, none, a});
  EXPECT_NEAR(avg.cut_discrepancy, (2.0 / std::sqrt(3.0) + 0.0) / 2.0, 1e-12);
  EXPECT_NEAR(avg.rand_index,
              (compare_segmentations(cube(), a, b).rand_index +
               compare_segmentations(cube(), a, none).rand_index) /
                  3.0,
              1e-15);
}

TEST(SegmentationMetrics, RejectsWrongLengths) {
  EXPECT_THROW(compare_segmentations(cube(), std::vector<int>(11, 0), std::vector<int>(12, 0)),
               PreconditionError);
  EXPECT_THROW(average_scores(cube(), std::vector<int>(12, 0), {}), PreconditionError);
}

TEST(PsbReader, ReadsEveryHumanSegmentationInOrder) {
  const auto dir = testing::scratch_dir();
  std::filesystem::create_directories(dir / "gt" / "7");
  auto write = [](const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p) << text;
  };
  write(dir / "gt" / "7" / "7_10.seg", "1\n1\n0\n");
  write(dir / "gt" / "7" / "7_2.seg", " 0\n1 \n2\n\n");
  write(dir / "gt" / "7" / "notes.txt", "x");
  write(dir / "gt" / "8.seg", "0\n0\n");
  const auto h = read_psb_segmentations(dir / "gt", "7", 3);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(h[1], (std::vector<int>{1, 1, 0}));
  EXPECT_EQ(read_psb_segmentations(dir / "gt", "8", 2).size(), 1u);
  EXPECT_TRUE(read_psb_segmentations(dir / "gt", "9", 2).empty());
  EXPECT_THROW(read_psb_segmentations(dir / "gt", "8", 3), InputError);
  write(dir / "bad.seg", "0\nx\n");
  EXPECT_THROW(read_segment_ids(dir / "bad.seg", -1), InputError);
  EXPECT_EQ(psb_category("1"), "Human");
  EXPECT_EQ(psb_category("381"), "FourLeg");
  EXPECT_EQ(psb_category("chair"), "");
}

}  // namespace
}  // namespace partsynth

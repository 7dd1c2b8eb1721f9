#include "partsynth/io/seg_file.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

TEST(SegFile, ReadsOneLabelPerLine) {
  auto p = write_file(scratch_dir(), "a.seg", "1\n 2 \r\n3\n-1\n\n\n");
  Eigen::VectorXi l = read_seg(p, 4);
  Eigen::VectorXi e(4);
  e << 1, 2, 3, -1;
  EXPECT_EQ(l, e);
  EXPECT_EQ(read_seg(write_file(scratch_dir(), "b.seg", "7\n8"), 2), (Eigen::Vector2i(7, 8)));
}

TEST(SegFile, CountMismatchNamesBothCounts) {
  auto p = write_file(scratch_dir(), "short.seg", "1\n2\n3\n");
  expect_input_error([&] { read_seg(p, 5); }, "short.seg", "",
                     "has 3 labels but the mesh has 5 faces");
  EXPECT_EQ(read_seg(p, -1).size(), 3);  // -1: no check
}

TEST(SegFile, BadLines) {
  auto dir = scratch_dir();
  auto p1 = write_file(dir, "text.seg", "1\n2\nback\n");
  expect_input_error([&] { read_seg(p1, 3); }, "text.seg", "line 3",
                     "label 'back' is not an integer");
  auto p2 = write_file(dir, "float.seg", "1\n2.5\n");
  expect_input_error([&] { read_seg(p2, 2); }, "float.seg", "line 2",
                     "label '2.5' is not an integer");
  auto p3 = write_file(dir, "gap.seg", "1\n\n2\n");
  expect_input_error([&] { read_seg(p3, 2); }, "gap.seg", "line 2",
                     "empty line before the last label");
  auto p4 = write_file(dir, "neg.seg", "1\n-2\n");
  expect_input_error([&] { read_seg(p4, 2); }, "neg.seg", "line 2", "label -2 is invalid");
  auto p5 = write_file(dir, "two.seg", "1 2\n");
  expect_input_error([&] { read_seg(p5, 1); }, "two.seg", "line 1",
                     "label '1 2' is not an integer");
  expect_input_error([&] { read_seg(dir / "none.seg", 1); }, "none.seg", "",
                     "cannot open file: No such file or directory");
}

TEST(SegFile, WriteReadRoundTrip) {
  auto dir = scratch_dir();
  Eigen::VectorXi l(5);
  l << 0, 3, -1, 12, 3;
  write_seg(dir / "out.seg", l);
  EXPECT_EQ(testing::slurp(dir / "out.seg"), "0\n3\n-1\n12\n3\n");
  EXPECT_EQ(read_seg(dir / "out.seg", 5), l);
}

}  // namespace
}  // namespace partsynth

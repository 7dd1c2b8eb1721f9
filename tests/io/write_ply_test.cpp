#include "partsynth/io/write_ply.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "partsynth/io/ply_reader.h"

namespace partsynth {
namespace {

using testing::scratch_dir;

void round_trip(bool ascii) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels[3] = -1;
  const LabelSet labels = testing::three_labels();
  write_ply(dir / "out.ply", s, labels, ascii);
  const std::string text = testing::slurp(dir / "out.ply");
  EXPECT_EQ(
      text.rfind(ascii ? "ply\nformat ascii 1.0\n" : "ply\nformat binary_little_endian 1.0\n", 0),
      0u);
  EXPECT_NE(text.find("property int label\n"), std::string::npos);
  MeshFile m = read_ply(dir / "out.ply");
  testing::expect_same_geometry(m.shape, s, 1e-12);
  EXPECT_EQ(m.shape.mesh.V,
            s.mesh.V);  // doubles (binary) or shortest round-trip text (ascii): exact
  EXPECT_EQ(m.shape.labels, s.labels);
  EXPECT_TRUE(m.has_labels);
  EXPECT_EQ(m.raw_label_names, labels.names);
  EXPECT_EQ(m.shape.components, s.components);
  EXPECT_EQ(m.shape.component_names, s.component_names);
}

TEST(WritePly, BinaryRoundTrip) { round_trip(false); }
TEST(WritePly, AsciiRoundTrip) { round_trip(true); }

TEST(WritePly, BinarySize) {
  auto dir = scratch_dir();
  const Shape s = testing::two_tets();
  write_ply(dir / "out.ply", s, testing::three_labels());
  const std::string text = testing::slurp(dir / "out.ply");
  const size_t header = text.find("end_header\n") + 11;
  EXPECT_EQ(text.size() - header, 8u * 24 + 8u * (1 + 12 + 4 + 4 + 3));  // + red green blue
}

TEST(WritePly, InvalidShapeThrowsAndWritesNothing) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.mesh.V(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(write_ply(dir / "bad.ply", s, testing::three_labels()), UsageError);
  EXPECT_TRUE(testing::list_dir(dir).empty());
}

}  // namespace
}  // namespace partsynth

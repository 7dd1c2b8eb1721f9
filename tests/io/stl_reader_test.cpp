#include "partsynth/io/stl_reader.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "partsynth/io/mesh_file.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

/// Two triangles of the unit square sharing the edge (1,0,0)-(0,1,0).
const char* k_square_ascii = R"(solid square
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex 1 0 0
      vertex 1 1 0
      vertex 0 1 0
    endloop
  endfacet
endsolid square
)";

/// Binary STL of the same square; `attr` is each facet's attribute word, `header` the first bytes.
std::string square_binary(uint16_t attr0, uint16_t attr1, const std::string& header = "binary") {
  std::string s = header;
  s.resize(80, ' ');
  testing::put<uint32_t>(s, 2);
  const float tri[2][9] = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};
  const uint16_t attr[2] = {attr0, attr1};
  for (int t = 0; t < 2; ++t) {
    for (float n : {0.f, 0.f, 1.f}) testing::put<float>(s, n);
    for (float x : tri[t]) testing::put<float>(s, x);
    testing::put<uint16_t>(s, attr[t]);
  }
  return s;
}

TEST(StlReader, AsciiWeldsSharedCorners) {
  const auto dir = scratch_dir();
  const MeshFile m = read_mesh_file(write_file(dir, "square.STL", k_square_ascii));
  EXPECT_EQ(m.shape.name, "square");
  ASSERT_EQ(m.shape.mesh.num_vertices(), 4);  // 6 corners, 4 distinct points
  ASSERT_EQ(m.shape.num_faces(), 2);
  EXPECT_EQ(m.shape.mesh.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.shape.mesh.F.row(1), Eigen::RowVector3i(1, 3, 2));
  EXPECT_EQ(m.shape.mesh.V.row(3), Eigen::RowVector3d(1, 1, 0));
  EXPECT_EQ(m.shape.components, Eigen::Vector2i(0, 0));  // one connected piece
  EXPECT_FALSE(m.has_labels);
  EXPECT_EQ(m.shape.labels, Eigen::Vector2i(-1, -1));
  EXPECT_TRUE(m.face_colors.empty());
}

TEST(StlReader, BinaryEvenWhenTheHeaderSaysSolid) {
  const auto dir = scratch_dir();
  for (const std::string header : {"binary", "solid but binary"}) {
    const MeshFile m = read_stl(write_file(dir, "b.stl", square_binary(0, 0, header)));
    ASSERT_EQ(m.shape.mesh.num_vertices(), 4) << header;
    EXPECT_EQ(m.shape.mesh.F.row(1), Eigen::RowVector3i(1, 3, 2)) << header;
    EXPECT_TRUE(m.face_colors.empty()) << header;  // bit 15 clear: no colour
  }
}

TEST(StlReader, BinaryAttributeColours) {
  const auto dir = scratch_dir();
  // Bit 15 set: red 31 (bits 10-14) -> 255; second facet: blue 16 -> 132 (16 << 3 | 16 >> 2).
  const MeshFile m =
      read_stl(write_file(dir, "c.stl", square_binary(0x8000 | 31 << 10, 0x8000 | 16)));
  ASSERT_EQ(m.face_colors.size(), 2u);
  EXPECT_EQ(m.face_colors[0], 0xFF0000);
  EXPECT_EQ(m.face_colors[1], 132);
}

TEST(StlReader, SeveralAsciiSolidsAreComponents) {
  const auto dir = scratch_dir();
  std::string two = k_square_ascii;
  std::string second = k_square_ascii;
  second.replace(second.find("solid square"), 12, "solid lid");
  two += second;
  const MeshFile m = read_stl(write_file(dir, "two.stl", two));
  ASSERT_EQ(m.shape.num_faces(), 4);
  EXPECT_EQ(m.shape.mesh.num_vertices(), 4);  // the same corners: welded across solids
  EXPECT_EQ(m.shape.components, Eigen::Vector4i(0, 0, 1, 1));
  EXPECT_EQ(m.shape.component_names, (std::vector<std::string>{"square", "lid"}));
}

TEST(StlReader, MalformedFilesNameTheElement) {
  const auto dir = scratch_dir();
  std::string truncated = square_binary(0, 0);
  truncated.resize(truncated.size() - 1);
  expect_input_error([&] { read_stl(write_file(dir, "t.stl", truncated)); }, "t.stl", "header",
                     "binary STL says 2 facets (184 bytes) but the file has 183 bytes");
  std::string nan_facet = square_binary(0, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nan_facet[84 + 50 + 12 + 4], &nan, 4);
  expect_input_error([&] { read_stl(write_file(dir, "n.stl", nan_facet)); }, "n.stl", "facet 1",
                     "non-finite coordinate");
  std::string bad_number = k_square_ascii;
  bad_number.replace(bad_number.find("vertex 1 1 0"), 12, "vertex 1 x 0");
  expect_input_error([&] { read_stl(write_file(dir, "x.stl", bad_number)); }, "x.stl", "line 12",
                     "vertex coordinate 'x' is not a number");
  std::string no_endloop = k_square_ascii;
  no_endloop.erase(no_endloop.find("endloop"), 7);
  expect_input_error([&] { read_stl(write_file(dir, "e.stl", no_endloop)); }, "e.stl", "line 8",
                     "expected 'vertex' or 'endloop', got 'endfacet'");
  expect_input_error([&] { read_stl(write_file(dir, "open.stl", "solid a\n")); }, "open.stl",
                     "line 1", "no 'endsolid' for solid 'a'");
  expect_input_error([&] { read_stl(write_file(dir, "empty.stl", "solid a\nendsolid a\n")); },
                     "empty.stl", "", "the mesh has no faces");
  expect_input_error([&] { read_stl(write_file(dir, "junk.stl", "hello")); }, "junk.stl", "header",
                     "not an STL file");
}

}  // namespace
}  // namespace partsynth

#include "partsynth/io/ply_reader.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::put;
using testing::scratch_dir;
using testing::write_file;

// Square (quad) + triangle sharing nothing, with extra properties everywhere.
const char* k_ascii =
    "ply\n"
    "format ascii 1.0\n"
    "comment made by hand\n"
    "obj_info anything\n"
    "element vertex 7\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "property uchar red\n"
    "property list uchar float extra\n"
    "element edge 1\n"
    "property int vertex1\n"
    "property int vertex2\n"
    "element face 2\n"
    "property uchar flags\n"
    "property list uchar int vertex_indices\n"
    "property list uchar float texcoord\n"
    "property short label\n"
    "end_header\n"
    "0 0 0 255 0\n"
    "1 0 0 255 2 0.5 0.5\n"
    "1 1 0 255 0\n"
    "0 1 0.25 255 1 7\n"
    "5 5 5 0 0\n"
    "6 5 5 0 0\n"
    "5 6 5 0 0\n"
    "0 1\n"
    "9 4 0 1 2 3 2 0.1 0.2 7\n"
    "9 3 4 5 6 0 -1\n";

TEST(PlyReader, AsciiWithExtraPropertiesAndElements) {
  auto p = write_file(scratch_dir(), "square.ply", k_ascii);
  MeshFile m = read_ply(p);
  const Shape& s = m.shape;
  EXPECT_EQ(s.name, "square");
  ASSERT_EQ(s.mesh.V.rows(), 7);
  EXPECT_EQ(s.mesh.V(3, 2), 0.25);
  Eigen::MatrixXi F(3, 3);
  F << 0, 1, 2, 0, 2, 3, 4, 5, 6;
  EXPECT_EQ(s.mesh.F, F);
  EXPECT_TRUE(m.has_labels);
  Eigen::VectorXi labels(3);
  labels << 7, 7, -1;
  EXPECT_EQ(s.labels, labels);
  Eigen::VectorXi comps(3);
  comps << 0, 0, 1;  // connected components (no component property)
  EXPECT_EQ(s.components, comps);
}

/// A binary PLY of a tetrahedron with double coords, uint counts, ushort indices, char labels,
/// a vertex list property and an element after the faces.
std::string binary_tet(bool big_endian, int truncate_by = 0) {
  std::string s = "ply\nformat ";
  s += big_endian ? "binary_big_endian" : "binary_little_endian";
  s += " 1.0\r\n"
       "comment partsynth-label 0 seat\n"
       "comment partsynth-label 2 arm rest\n"
       "element vertex 4\n"
       "property double x\nproperty int16 junk\nproperty double y\nproperty double z\n"
       "property list uint8 int32 more\n"
       "element face 4\n"
       "property list uint ushort vertex_index\n"
       "property char label\n"
       "property float quality\n"
       "element material 1\n"
       "property uchar r\n"
       "end_header\n";
  const double V[4][3] = {{0, 0, 0}, {1.0 / 3.0, 0, 0}, {0, 1e-300, 0}, {0, 0, -7.5}};
  for (int v = 0; v < 4; ++v) {
    put<double>(s, V[v][0], big_endian);
    put<int16_t>(s, -3, big_endian);
    put<double>(s, V[v][1], big_endian);
    put<double>(s, V[v][2], big_endian);
    put<uint8_t>(s, static_cast<uint8_t>(v % 2), big_endian);
    if (v % 2) put<int32_t>(s, 99, big_endian);
  }
  const uint16_t F[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const int8_t L[4] = {0, 0, 2, -1};
  for (int f = 0; f < 4; ++f) {
    put<uint32_t>(s, 3, big_endian);
    for (int k = 0; k < 3; ++k) put<uint16_t>(s, F[f][k], big_endian);
    put<int8_t>(s, L[f], big_endian);
    put<float>(s, 0.5f, big_endian);
  }
  put<uint8_t>(s, 200, big_endian);
  s.resize(s.size() - static_cast<size_t>(truncate_by));
  return s;
}

void expect_binary_tet(const MeshFile& m) {
  const Shape& s = m.shape;
  ASSERT_EQ(s.mesh.V.rows(), 4);
  EXPECT_EQ(s.mesh.V(1, 0), 1.0 / 3.0);
  EXPECT_EQ(s.mesh.V(2, 1), 1e-300);
  EXPECT_EQ(s.mesh.V(3, 2), -7.5);
  Eigen::MatrixXi F(4, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  EXPECT_EQ(s.mesh.F, F);
  Eigen::VectorXi L(4);
  L << 0, 0, 2, -1;
  EXPECT_EQ(s.labels, L);
  EXPECT_TRUE(m.has_labels);
  EXPECT_EQ(m.raw_label_names, (std::vector<std::string>{"seat", "", "arm rest"}));
  EXPECT_EQ(s.components, Eigen::VectorXi::Zero(4));
}

TEST(PlyReader, BinaryLittleEndian) {
  expect_binary_tet(read_ply(write_file(scratch_dir(), "tet.ply", binary_tet(false))));
}

TEST(PlyReader, BinaryBigEndian) {
  expect_binary_tet(read_ply(write_file(scratch_dir(), "tet.ply", binary_tet(true))));
}

TEST(PlyReader, BinaryTruncated) {
  auto dir = scratch_dir();
  // Cut inside the last face (the trailing material element is 1 byte, a face 12 bytes).
  expect_input_error([&] { read_ply(write_file(dir, "cut.ply", binary_tet(false, 5))); }, "cut.ply",
                     "face 3", "unexpected end of file (binary data truncated)");
  // Cut right after the vertices: face 0 is missing entirely.
  std::string s = binary_tet(true);
  const size_t header = s.find("end_header\n") + 11;
  s.resize(header + 4 * (3 * 8 + 2 + 1) + 2 * 4);
  expect_input_error(
      [&] { read_ply(write_file(dir, "cut2.ply", s)); }, "cut2.ply", "face 0",
      "unexpected end of file (binary data truncated): the header says 4 'face' elements");
  // Cut inside a vertex.
  s.resize(header + 30);
  expect_input_error([&] { read_ply(write_file(dir, "cut3.ply", s)); }, "cut3.ply", "vertex 1",
                     "unexpected end of file (binary data truncated)");
}

TEST(PlyReader, BinaryIndexOutOfRangeAndNan) {
  auto dir = scratch_dir();
  std::string h =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  std::string s = h;
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put<float>(s, x);
  put<uint8_t>(s, 3);
  for (uint32_t i : {0u, 1u, 4000000000u}) put<uint32_t>(s, i);
  expect_input_error([&] { read_ply(write_file(dir, "oob.ply", s)); }, "oob.ply", "face 0",
                     "vertex index 4000000000 out of range [0, 3)");
  s = h;
  for (float x : {0.f, 0.f, 0.f, 1.f, std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f, 1.f, 0.f})
    put<float>(s, x);
  expect_input_error([&] { read_ply(write_file(dir, "nan.ply", s)); }, "nan.ply", "vertex 1",
                     "non-finite coordinate y");
}

struct BadPly {
  const char* name;
  const char* content;
  const char* element;
  const char* problem;
};

#define PLY_HEAD                                                                                 \
  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float " \
  "z\n"
#define PLY_FACE "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
#define PLY_VERTS "0 0 0\n1 0 0\n0 1 0\n"

class PlyReaderBadInput : public ::testing::TestWithParam<BadPly> {};

TEST_P(PlyReaderBadInput, NamesFileElementAndProblem) {
  const BadPly& c = GetParam();
  auto p = write_file(scratch_dir(), std::string(c.name) + ".ply", c.content);
  expect_input_error([&] { read_ply(p); }, std::string(c.name) + ".ply", c.element, c.problem);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PlyReaderBadInput,
    ::testing::Values(
        BadPly{"not_ply", "OFF\n3 1 0\n", "header", "not a PLY file"},
        BadPly{"no_end_header", PLY_HEAD "element face 1\n", "header", "no 'end_header' line"},
        BadPly{"no_format", "ply\nelement vertex 0\nend_header\n", "header",
               "missing 'format' line"},
        BadPly{"bad_format", "ply\nformat binary_middle_endian 1.0\n", "line 2",
               "unknown PLY format 'binary_middle_endian'"},
        BadPly{"bad_type", "ply\nformat ascii 1.0\nelement vertex 3\nproperty flot x\n", "line 4",
               "unknown property type 'flot'"},
        BadPly{"bad_count", "ply\nformat ascii 1.0\nelement vertex -3\n", "line 3",
               "element count '-3' is not a non-negative integer"},
        BadPly{"orphan_property", "ply\nformat ascii 1.0\nproperty float x\n", "line 3",
               "property before any element"},
        BadPly{"unknown_keyword", "ply\nformat ascii 1.0\nelemnt vertex 3\n", "line 3",
               "unknown header keyword 'elemnt'"},
        BadPly{
            "no_x",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float y\nproperty float z\n" PLY_FACE
                PLY_VERTS "3 0 1 2\n",
            "header", "element 'vertex' has no property 'x'"},
        BadPly{"no_faces_element", PLY_HEAD "end_header\n" PLY_VERTS, "header",
               "no 'face' element"},
        BadPly{"no_index_list",
               PLY_HEAD "element face 1\nproperty int a\nend_header\n" PLY_VERTS "1\n", "header",
               "no list property 'vertex_indices' or 'vertex_index'"},
        BadPly{"float_label",
               PLY_HEAD "element face 1\nproperty list uchar int vertex_indices\nproperty float "
                        "label\nend_header\n",
               "header", "face property 'label' must be a scalar integer"},
        BadPly{"zero_faces",
               PLY_HEAD
               "element face 0\nproperty list uchar int vertex_indices\nend_header\n" PLY_VERTS,
               "header", "the mesh has no faces"},
        BadPly{"few_vertices", PLY_HEAD PLY_FACE "0 0 0\n1 0 0\n", "vertex 2",
               "unexpected end of file: the header says 3 'vertex' elements but the data ends at "
               "element 2"},
        BadPly{"few_faces",
               PLY_HEAD
               "element face 2\nproperty list uchar int vertex_indices\nend_header\n" PLY_VERTS
               "3 0 1 2\n",
               "face 1", "unexpected end of file: the header says 2 'face' elements"},
        BadPly{"cut_face", PLY_HEAD PLY_FACE PLY_VERTS "3 0 1\n", "line 13",
               "face 0: unexpected end of file"},
        BadPly{"text_coord", PLY_HEAD PLY_FACE "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "line 11",
               "vertex 1: 'zero' is not a number"},
        BadPly{"inf_coord", PLY_HEAD PLY_FACE "0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n", "line 12",
               "vertex 2: non-finite coordinate y"},
        BadPly{"text_index", PLY_HEAD PLY_FACE PLY_VERTS "3 0 1 b\n", "line 13",
               "face 0: 'b' is not an integer"},
        BadPly{"index_too_big", PLY_HEAD PLY_FACE PLY_VERTS "3 0 1 3\n", "line 13",
               "face 0: vertex index 3 out of range [0, 3)"},
        BadPly{"index_negative", PLY_HEAD PLY_FACE PLY_VERTS "3 0 -2 1\n", "line 13",
               "face 0: vertex index -2 out of range [0, 3)"},
        BadPly{"polygon_2", PLY_HEAD PLY_FACE PLY_VERTS "2 0 1\n", "line 13",
               "face 0: face has 2 vertices (need at least 3)"},
        // Found by fuzz_ply: a face element with labels and a second one without read past the
        // end of the labels.
        BadPly{"face_twice",
               PLY_HEAD "element face 1\nproperty list uchar int vertex_indices\nproperty int "
                        "label\nelement face 1\nproperty list uchar int vertex_indices\n"
                        "end_header\n" PLY_VERTS "3 0 1 2 0\n3 0 1 2\n",
               "line 10", "element 'face' is declared twice"},
        BadPly{"bad_label",
               PLY_HEAD "element face 1\nproperty list uchar int vertex_indices\nproperty int "
                        "label\nend_header\n" PLY_VERTS "3 0 1 2 -4\n",
               "line 14", "face 0: label -4 is invalid"}),
    [](const ::testing::TestParamInfo<BadPly>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(PlyReader, MissingFile) {
  auto dir = scratch_dir();
  expect_input_error([&] { read_ply(dir / "gone.ply"); }, "gone.ply", "",
                     "cannot open file: No such file or directory");
}

}  // namespace
}  // namespace partsynth

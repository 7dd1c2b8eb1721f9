#include "partsynth/io/off_reader.h"

#include <gtest/gtest.h>
#include <time.h>

#include <cstdio>

#include "io_test_util.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

const char* k_two_triangles_and_quad =
    "OFF\n"
    "# a comment line\n"
    "7 3 0\n"
    "0 0 0\n"
    "1 0 0   # inline comment\n"
    "0 1 0\n"
    "\n"
    "5 5 5\n"
    "6 5 5\n"
    "6 6 5\n"
    "5 6 5.5e-1\n"
    "3 0 1 2\n"
    "4 3 4 5 6\n"
    "3 2 1 0\n";

TEST(OffReader, ReadsVerticesFacesAndComponents) {
  auto p = write_file(scratch_dir(), "mesh.off", k_two_triangles_and_quad);
  MeshFile m = read_off(p);
  const Shape& s = m.shape;
  EXPECT_EQ(s.name, "mesh");
  EXPECT_EQ(s.source_path, p.string());
  ASSERT_EQ(s.mesh.V.rows(), 7);
  EXPECT_EQ(s.mesh.V(1, 0), 1.0);
  EXPECT_EQ(s.mesh.V(6, 2), 0.55);
  Eigen::MatrixXi F(4, 3);
  F << 0, 1, 2, 3, 4, 5, 3, 5, 6, 2, 1, 0;  // the quad is fan-triangulated
  EXPECT_EQ(s.mesh.F, F);
  Eigen::VectorXi comps(4);
  comps << 0, 1, 1, 0;
  EXPECT_EQ(s.components, comps);
  EXPECT_EQ(s.num_components(), 2);
  EXPECT_FALSE(m.has_labels);
  EXPECT_EQ(s.labels, Eigen::VectorXi::Constant(4, -1));
}

TEST(OffReader, CountsOnHeaderLineCrlfAndColorVariant) {
  auto p =
      write_file(scratch_dir(), "c.off",
                 "COFF 3 1 0\r\n0 0 0 255 0 0 255\r\n1 0 0 0 255 0 255\r\n0 1 0 0 0 255 255\r\n"
                 "3 0 1 2 0.5 0.5 0.5\r\n");
  MeshFile m = read_off(p);
  EXPECT_EQ(m.shape.mesh.V.rows(), 3);
  EXPECT_EQ(m.shape.mesh.F.rows(), 1);
  EXPECT_EQ(m.shape.mesh.V(2, 1), 1.0);
}

TEST(OffReader, NormalVariantAndScientificNotation) {
  auto p = write_file(scratch_dir(), "n.off",
                      "NOFF\n3 1\n+1e-3 0 0 0 0 1\n1.5E2 0 0 0 0 1\n0 -.25 0 0 0 1\n3 0 1 2\n");
  MeshFile m = read_off(p);
  EXPECT_DOUBLE_EQ(m.shape.mesh.V(0, 0), 1e-3);
  EXPECT_DOUBLE_EQ(m.shape.mesh.V(1, 0), 150.0);
  EXPECT_DOUBLE_EQ(m.shape.mesh.V(2, 1), -0.25);
}

struct BadOff {
  const char* name;
  const char* content;
  const char* element;
  const char* problem;
};

class OffReaderBadInput : public ::testing::TestWithParam<BadOff> {};

TEST_P(OffReaderBadInput, NamesFileElementAndProblem) {
  const BadOff& c = GetParam();
  auto p = write_file(scratch_dir(), std::string(c.name) + ".off", c.content);
  expect_input_error([&] { read_off(p); }, std::string(c.name) + ".off", c.element, c.problem);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, OffReaderBadInput,
    ::testing::Values(
        BadOff{"empty", "", "header", "empty file"},
        BadOff{"no_header", "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "line 1",
               "expected 'OFF' header, got '3'"},
        BadOff{"binary", "OFF BINARY\n", "line 1", "binary OFF is not supported"},
        BadOff{"no_counts", "OFF\n# only a comment\n", "header", "missing counts line"},
        BadOff{"bad_count", "OFF\n3 x 0\n", "line 2", "count 'x' is not a non-negative integer"},
        BadOff{"zero_faces", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n", "line 2",
               "the mesh has no faces"},
        BadOff{"few_vertices", "OFF\n8 1 0\n0 0 0\n1 0 0\n0 1 0\n", "vertex 3",
               "unexpected end of file: the header says 8 vertices but only 3 were found"},
        BadOff{"few_faces", "OFF\n3 4 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n", "face 2",
               "unexpected end of file: the header says 4 faces but only 2 were found"},
        BadOff{"text_coord", "OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n", "line 4",
               "vertex 1: coordinate 'abc' is not a number"},
        BadOff{"short_vertex", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 4",
               "vertex 1: expected 3 coordinates, got 2"},
        BadOff{"nan_coord", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n", "line 5",
               "vertex 2: non-finite coordinate 'nan'"},
        BadOff{"inf_coord", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0 -inf\n3 0 1 2\n", "line 5",
               "vertex 2: non-finite coordinate '-inf'"},
        BadOff{"index_too_big", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n", "line 7",
               "face 1: vertex index 3 out of range [0, 3)"},
        BadOff{"index_negative", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "line 6",
               "face 0: vertex index -1 out of range [0, 3)"},
        BadOff{"index_text", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 two\n", "line 6",
               "face 0: vertex index 'two' is not an integer"},
        BadOff{"index_float", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.0\n", "line 6",
               "face 0: vertex index '2.0' is not an integer"},
        BadOff{"polygon_2", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "line 6",
               "face 0 has 2 vertices (need at least 3)"},
        BadOff{"short_polygon", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 2\n", "line 7",
               "face 0: expected 4 vertex indices, got 3"},
        BadOff{"four_d", "4OFF\n", "line 1", "unsupported OFF variant"}),
    [](const ::testing::TestParamInfo<BadOff>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(OffReader, MissingFile) {
  auto dir = scratch_dir();
  expect_input_error([&] { read_off(dir / "nope.off"); }, "nope.off", "",
                     "cannot open file: No such file or directory");
}

TEST(OffReader, ParsesALargeGridExactly) {
  // A 400x400 grid: 160k vertices, 318k triangles.
  const int n = 400;
  std::string s =
      "OFF\n" + std::to_string(n * n) + " " + std::to_string(2 * (n - 1) * (n - 1)) + " 0\n";
  char buf[96];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      std::snprintf(buf, sizeof buf, "%.10f %.10f %.10f\n", i * 0.0123456789, j * 0.0987654321,
                    (i * j) * 1e-5);
      s += buf;
    }
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j) {
      const int a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      std::snprintf(buf, sizeof buf, "3 %d %d %d\n3 %d %d %d\n", a, b, d, a, d, c);
      s += buf;
    }
  auto p = write_file(scratch_dir(), "grid.off", s);
  // The rate is printed for information only: speed is measured by the benchmarks, not by tests.
  auto cpu_seconds = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const double t0 = cpu_seconds();
  MeshFile m = read_off(p);
  const double secs = cpu_seconds() - t0;
  const double rate = m.shape.num_faces() / secs;
  std::printf(
      "read_off: %d faces in %.3f s CPU = %.1f M faces/s (incl. vertices, components, checks)\n",
      m.shape.num_faces(), secs, rate / 1e6);
  EXPECT_EQ(m.shape.num_faces(), 2 * (n - 1) * (n - 1));
  EXPECT_EQ(m.shape.num_components(), 1);
}

}  // namespace
}  // namespace partsynth

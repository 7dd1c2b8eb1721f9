#include "partsynth/io/obj_reader.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

TEST(ObjReader, GroupsBecomeNamedComponents) {
  auto p = write_file(scratch_dir(), "chair.obj",
                      "# foreign file\n"
                      "mtllib chair.mtl\n"
                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                      "v 5 5 5 1.0\nv 6 5 5\nv 5 6 5 0.1 0.2 0.3\n"
                      "vt 0 0\nvn 0 0 1\n"
                      "g seat\n"
                      "usemtl wood\n"
                      "f 1/1/1 2/1/1 3/1/1 4/1/1\n"  // quad -> 2 triangles
                      "o leg\n"
                      "f -3//1 -2//1 -1//1\n"  // relative indices: 5 6 7
                      "g seat\n"
                      "f 1 3 4\n");
  MeshFile m = read_obj(p);
  const Shape& s = m.shape;
  EXPECT_EQ(s.name, "chair");
  ASSERT_EQ(s.mesh.V.rows(), 7);
  EXPECT_EQ(s.mesh.V(6, 1), 6.0);
  ASSERT_EQ(s.mesh.F.rows(), 4);
  EXPECT_EQ(s.mesh.F.row(2), Eigen::RowVector3i(4, 5, 6));
  EXPECT_EQ(s.mesh.F.row(3), Eigen::RowVector3i(0, 2, 3));
  Eigen::VectorXi comps(4);
  comps << 0, 0, 1, 0;  // the second "g seat" is the same component
  EXPECT_EQ(s.components, comps);
  EXPECT_EQ(s.component_names, (std::vector<std::string>{"seat", "leg"}));
  EXPECT_FALSE(m.has_labels);
  EXPECT_EQ(s.labels, Eigen::VectorXi::Constant(4, -1));
  // Quad split keeps the polygon's vertices.
  for (int f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) EXPECT_LT(s.mesh.F(f, k), 4);
}

TEST(ObjReader, NoGroupsMeansConnectedComponents) {
  auto p = write_file(
      scratch_dir(), "plain.obj",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf 1 2 3\nf 4 5 6\nf 3 2 1\n");
  MeshFile m = read_obj(p);
  Eigen::VectorXi comps(3);
  comps << 0, 1, 0;
  EXPECT_EQ(m.shape.components, comps);
}

TEST(ObjReader, PentagonIsTriangulated) {
  auto p = write_file(scratch_dir(), "penta.obj",
                      "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nf 1 2 3 4 5\n");
  MeshFile m = read_obj(p);
  EXPECT_EQ(m.shape.num_faces(), 3);
}

TEST(ObjReader, PartGroupNamesGiveLabels) {
  auto p = write_file(scratch_dir(), "parts.obj",
                      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                      "g part_0_seat\nf 1 2 3\n"
                      "g part_1_legs\nf 1 2 4\n"
                      "g part_2_unlabeled\nf 2 3 4\n"
                      "g part_3_seat\nf 1 3 4\n");
  MeshFile m = read_obj(p);
  EXPECT_TRUE(m.has_labels);
  EXPECT_EQ(m.raw_label_names, (std::vector<std::string>{"seat", "legs"}));
  Eigen::VectorXi labels(4), comps(4);
  labels << 0, 1, -1, 0;
  comps << 0, 1, 2, 3;
  EXPECT_EQ(m.shape.labels, labels);
  EXPECT_EQ(m.shape.components, comps);
}

struct BadObj {
  const char* name;
  const char* content;
  const char* element;
  const char* problem;
};

class ObjReaderBadInput : public ::testing::TestWithParam<BadObj> {};

TEST_P(ObjReaderBadInput, NamesFileElementAndProblem) {
  const BadObj& c = GetParam();
  auto p = write_file(scratch_dir(), std::string(c.name) + ".obj", c.content);
  expect_input_error([&] { read_obj(p); }, std::string(c.name) + ".obj", c.element, c.problem);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ObjReaderBadInput,
    ::testing::Values(
        BadObj{"text_coord", "v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "line 2",
               "vertex 1: coordinate 'x' is not a number"},
        BadObj{"short_vertex", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "line 2",
               "vertex 1: expected 3 coordinates, got 2"},
        BadObj{"nan_coord", "v 0 0 0\nv 1 0 0\nv 0 1 NaN\nf 1 2 3\n", "line 3",
               "vertex 2: non-finite coordinate 'NaN'"},
        BadObj{"index_too_big", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n", "line 5",
               "vertex index 4 out of range (the file has 3 vertices)"},
        BadObj{"index_zero", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "line 4",
               "vertex index 0 is invalid"},
        BadObj{"relative_too_far", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", "line 4",
               "relative vertex index -4 points before the first vertex"},
        BadObj{"text_index", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n", "line 4",
               "face vertex 'three' is not a vertex index"},
        BadObj{"bad_slashes", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/a 2 3\n", "line 4",
               "face vertex '1/a' is malformed"},
        BadObj{"polygon_2", "v 0 0 0\nv 1 0 0\nf 1 2\n", "line 3",
               "face has 2 vertices (need at least 3)"},
        BadObj{"no_faces", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "", "the mesh has no faces"},
        BadObj{"bad_partsynth_comment", "# partsynth-part 0 x 1\nv 0 0 0\n", "line 1",
               "bad '# partsynth-part"},
        BadObj{"line_zero_index", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nl 0 1\n", "line 5",
               "tinyobjloader error: Failed parse `l' line"},
        BadObj{"texcoord_oob", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/5 3/1\n", "line 5",
               "tinyobjloader warning: Vertex texcoord indices out of bounds"}),
    [](const ::testing::TestParamInfo<BadObj>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(ObjReader, MissingFile) {
  auto dir = scratch_dir();
  expect_input_error([&] { read_obj(dir / "gone.obj"); }, "gone.obj", "",
                     "cannot open file: No such file or directory");
}

}  // namespace
}  // namespace partsynth

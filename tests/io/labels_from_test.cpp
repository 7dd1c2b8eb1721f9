#include "partsynth/io/labels_from.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/io/mesh_file.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

/// A quad (two triangles) and a separate triangle; face colours red, red, green.
const char* k_face_colour_ply = R"(ply
format ascii 1.0
element vertex 7
property float x
property float y
property float z
element face 3
property list uchar int vertex_indices
property uchar red
property uchar green
property uchar blue
end_header
0 0 0
1 0 0
1 1 0
0 1 0
5 0 0
6 0 0
5 1 0
3 0 1 2 255 0 0
3 0 2 3 255 0 0
3 4 5 6 0 255 0
)";

TEST(LabelsFrom, PlyFaceColours) {
  const auto dir = scratch_dir();
  MeshFile m = read_mesh_file(write_file(dir, "c.ply", k_face_colour_ply));
  ASSERT_EQ(m.face_colors, (std::vector<int>{0xFF0000, 0xFF0000, 0x00FF00}));
  EXPECT_FALSE(m.has_labels);
  take_labels_from(m, LabelSource::color, dir / "c.ply");
  EXPECT_TRUE(m.has_labels);
  // Raw labels in increasing 0xRRGGBB order: green (0x00ff00) before red.
  EXPECT_EQ(m.raw_label_names, (std::vector<std::string>{"#00ff00", "#ff0000"}));
  EXPECT_EQ(m.shape.labels, Eigen::Vector3i(1, 1, 0));
}

TEST(LabelsFrom, PlyVertexColoursByMajority) {
  const auto dir = scratch_dir();
  const std::string ply = R"(ply
format ascii 1.0
element vertex 4
property double x
property double y
property double z
property float red
property float green
property float blue
element face 2
property list uchar int vertex_indices
end_header
0 0 0 1 0 0
1 0 0 0 0 1
1 1 0 0 0 1
0 1 0 1 0 0
3 0 1 2
3 0 2 3
)";
  MeshFile m = read_mesh_file(write_file(dir, "v.ply", ply));
  // Face 0: corners red, blue, blue -> blue (two of three); face 1: red, blue, red -> red.
  ASSERT_EQ(m.face_colors, (std::vector<int>{0x0000FF, 0xFF0000}));
  take_labels_from(m, LabelSource::color, dir / "v.ply");
  EXPECT_EQ(m.raw_label_names, (std::vector<std::string>{"#0000ff", "#ff0000"}));
  EXPECT_EQ(m.shape.labels, Eigen::Vector2i(0, 1));
}

const char* k_material_obj = R"(mtllib m.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
f 1 2 3
usemtl wood
f 1 3 4
usemtl metal
f 1 2 4
usemtl wood
f 2 3 4
)";

TEST(LabelsFrom, ObjMaterials) {
  const auto dir = scratch_dir();
  MeshFile m = read_mesh_file(write_file(dir, "m.obj", k_material_obj));
  EXPECT_EQ(m.material_names, (std::vector<std::string>{"wood", "metal"}));
  EXPECT_EQ(m.face_materials, (std::vector<int>{-1, 0, 1, 0}));
  // No groups: one component per material, faces before any usemtl one more.
  EXPECT_EQ(m.shape.components, Eigen::Vector4i(2, 0, 1, 0));
  take_labels_from(m, LabelSource::material, dir / "m.obj");
  EXPECT_EQ(m.raw_label_names, m.material_names);
  EXPECT_EQ(m.shape.labels, Eigen::Vector4i(-1, 0, 1, 0));
}

TEST(LabelsFrom, CollectionTakesMaterialsOverSegFiles) {
  const auto dir = scratch_dir();
  write_file(dir, "m.obj", k_material_obj);
  write_file(dir, "m.seg", "0\n0\n0\n0\n");
  ImportOptions o;
  o.labels_from = LabelSource::material;
  const Collection c = read_collection(dir, o);
  ASSERT_EQ(c.shapes.size(), 1u);
  EXPECT_EQ(c.labels.names, (std::vector<std::string>{"wood", "metal"}));
  EXPECT_EQ(c.shapes[0].labels, Eigen::Vector4i(-1, 0, 1, 0));
  EXPECT_EQ(read_collection(dir).shapes[0].labels, Eigen::Vector4i(0, 0, 0, 0));  // .seg
}

TEST(LabelsFrom, NothingToTakeIsAnError) {
  const auto dir = scratch_dir();
  const auto off = write_file(dir, "t.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  MeshFile m = read_mesh_file(off);
  expect_input_error([&] { take_labels_from(m, LabelSource::color, off); }, "t.off", "",
                     "--labels-from color: the file has no vertex or face colours");
  expect_input_error([&] { take_labels_from(m, LabelSource::material, off); }, "t.off", "",
                     "--labels-from material: the file names no materials (usemtl)");
  EXPECT_EQ(parse_label_source("colour"), LabelSource::color);
  EXPECT_THROW(parse_label_source("texture"), UsageError);
}

}  // namespace
}  // namespace partsynth

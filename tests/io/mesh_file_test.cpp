#include "partsynth/io/mesh_file.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "partsynth/io/write_mesh_file.h"

namespace partsynth {
namespace {

using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

TEST(MeshFile, DispatchesByExtensionCaseInsensitive) {
  auto dir = scratch_dir();
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  auto p = write_file(dir, "Tri.OFF", off);
  MeshFile m = read_mesh_file(p);
  EXPECT_EQ(m.shape.name, "Tri");
  EXPECT_EQ(m.shape.source_path, p.string());
  EXPECT_EQ(m.shape.num_faces(), 1);
  const Shape s = testing::two_tets();
  const LabelSet labels = testing::three_labels();
  for (const char* name : {"a.obj", "b.PLY", "c.glb"}) {
    write_mesh_file(dir / name, s, labels);
    MeshFile r = read_mesh_file(dir / name);
    EXPECT_EQ(r.shape.num_faces(), 8) << name;
    EXPECT_EQ(r.shape.labels, s.labels) << name;
  }
  EXPECT_TRUE(is_mesh_file("x/y.GlTf"));
  EXPECT_TRUE(is_mesh_file("x/y.Stl"));
  EXPECT_FALSE(is_mesh_file("x/y.3ds"));
  EXPECT_EQ(lower_extension("a/B.Ply"), ".ply");
}

TEST(MeshFile, UnknownExtension) {
  auto p = write_file(scratch_dir(), "mesh.xyz", "whatever");
  expect_input_error([&] { read_mesh_file(p); }, "mesh.xyz", "",
                     "unknown mesh format '.xyz' (expected .off, .obj, .ply, .stl, .glb, .gltf)");
}

TEST(MeshFile, MissingFileForEveryFormat) {
  auto dir = scratch_dir();
  for (const char* name : {"m.off", "m.obj", "m.ply", "m.glb", "m.gltf"})
    expect_input_error([&] { read_mesh_file(dir / name); }, name, "",
                       "cannot open file: No such file or directory");
}

TEST(MeshFile, FinishChecksShapes) {
  MeshFile m;
  m.shape.mesh.V = Eigen::MatrixXd::Zero(3, 3);
  m.shape.mesh.F.resize(1, 3);
  m.shape.mesh.F << 0, 1, 3;
  expect_input_error([&] { finish_mesh_file(m, "x/y.obj"); }, "y.obj", "face 0",
                     "vertex index 3 out of range [0, 3)");
  m.shape.mesh.F << 0, 1, 2;
  m.shape.mesh.V(2, 2) = std::nan("");
  expect_input_error([&] { finish_mesh_file(m, "x/y.obj"); }, "y.obj", "vertex 2",
                     "non-finite coordinate");
  m.shape.mesh.V(2, 2) = 1;
  finish_mesh_file(m, "x/y.obj");
  EXPECT_EQ(m.shape.labels, Eigen::VectorXi::Constant(1, -1));
  EXPECT_EQ(m.shape.components, Eigen::VectorXi::Zero(1));
  EXPECT_EQ(m.shape.name, "y");
}

}  // namespace
}  // namespace partsynth

#include "partsynth/io/write_mesh_file.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

using testing::scratch_dir;

TEST(WriteMeshFile, DispatchesByExtension) {
  auto dir = scratch_dir();
  const Shape s = testing::two_tets();
  const LabelSet labels = testing::three_labels();
  write_mesh_file(dir / "a.OBJ", s, labels);
  write_mesh_file(dir / "b.ply", s, labels);
  write_mesh_file(dir / "c.Glb", s, labels);
  EXPECT_EQ(testing::slurp(dir / "a.OBJ").rfind("# partsynth OBJ", 0), 0u);
  EXPECT_EQ(testing::slurp(dir / "b.ply").rfind("ply\nformat binary_little_endian", 0), 0u);
  EXPECT_EQ(testing::slurp(dir / "c.Glb").rfind("glTF", 0), 0u);
  EXPECT_EQ(testing::list_dir(dir),
            (std::vector<std::string>{"a.OBJ", "a.mtl", "b.ply", "c.Glb"}));  // no temp files left
}

TEST(WriteMeshFile, UnsupportedExtensionIsUsageError) {
  auto dir = scratch_dir();
  for (const char* name : {"x.stl", "x"}) {
    try {
      write_mesh_file(dir / name, testing::two_tets(), testing::three_labels());
      ADD_FAILURE() << "expected UsageError for " << name;
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("unsupported output format"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("(expected .obj, .ply, .glb, .off)"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(testing::list_dir(dir).empty());
}

TEST(WriteMeshFile, FailingWriterLeavesNoFileAndKeepsOldOne) {
  auto dir = scratch_dir();
  const LabelSet labels = testing::three_labels();
  Shape bad = testing::two_tets();
  bad.mesh.F(5, 2) = 100;
  for (const char* name : {"n.obj", "n.ply", "n.glb"}) {
    EXPECT_THROW(write_mesh_file(dir / name, bad, labels), UsageError);
    EXPECT_FALSE(std::filesystem::exists(dir / name));
  }
  // A previous good file survives a failed overwrite.
  write_mesh_file(dir / "keep.ply", testing::two_tets(), labels);
  const std::string before = testing::slurp(dir / "keep.ply");
  EXPECT_THROW(write_mesh_file(dir / "keep.ply", bad, labels), UsageError);
  EXPECT_EQ(testing::slurp(dir / "keep.ply"), before);
  // Unwritable destination (missing folder): InputError, nothing created.
  testing::expect_input_error(
      [&] { write_mesh_file(dir / "missing" / "x.glb", testing::two_tets(), labels); }, "x.glb", "",
      "cannot write file");
  EXPECT_EQ(testing::list_dir(dir), std::vector<std::string>{"keep.ply"});
}

}  // namespace
}  // namespace partsynth

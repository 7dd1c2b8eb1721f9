#include "partsynth/io/write_collection.h"

#include <gtest/gtest.h>

#include "io_test_util.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/io/label_csv.h"
#include "partsynth/io/seg_file.h"

namespace partsynth {
namespace {

using testing::scratch_dir;

/// Two shapes with interleaved parts, an unlabeled face, a name that is no file name, a label
/// whose name needs CSV quoting, and a label no shape uses.
Collection small_collection() {
  Collection c;
  c.family = "tets";
  c.labels = testing::three_labels();
  c.labels.add("seat, left \"A\"");
  c.labels.add("unused");
  c.labels.colors[0] = {0.125f, 0.5f, 0.75f};
  Shape a = testing::two_tets();
  a.name = "a";
  a.labels << 1, -1, 1, 0, 3, 0, 2, 2;
  Shape b = testing::two_tets();
  b.name = "b/../odd";
  b.mesh.V *= 2.0 / 3.0;
  b.component_names = {"", "lid"};
  c.shapes = {a, b};
  return c;
}

/// Component names compared as a reader reports them: trailing empty names dropped.
std::vector<std::string> trimmed(std::vector<std::string> names) {
  while (!names.empty() && names.back().empty()) names.pop_back();
  return names;
}

void expect_equal_collections(const Collection& got, const Collection& want, double tol) {
  EXPECT_EQ(got.family, want.family);
  EXPECT_EQ(got.labels.names, want.labels.names);
  ASSERT_EQ(got.labels.colors.size(), want.labels.colors.size());
  for (size_t i = 0; i < want.labels.colors.size(); ++i)
    EXPECT_EQ(got.labels.colors[i], want.labels.colors[i]) << i;
  ASSERT_EQ(got.shapes.size(), want.shapes.size());
  for (size_t i = 0; i < want.shapes.size(); ++i) {
    const Shape &g = got.shapes[i], &w = want.shapes[i];
    EXPECT_EQ(g.name, w.name);
    testing::expect_same_geometry(g, w, tol);
    if (tol == 0) {
      EXPECT_EQ(g.mesh.V, w.mesh.V);
    }
    EXPECT_EQ(g.labels, w.labels) << w.name;
    EXPECT_EQ(g.components, w.components) << w.name;
    EXPECT_EQ(trimmed(g.component_names), trimmed(w.component_names)) << w.name;
  }
}

TEST(WriteCollection, EveryFormatReadsBackEqual) {
  const Collection c = small_collection();
  for (const char* format : {"off", "obj", "ply", "glb"}) {
    SCOPED_TRACE(format);
    const auto dir = scratch_dir() / format;
    CollectionWriteOptions o;
    o.format = parse_mesh_format(format);
    write_collection(dir, c, o);
    const std::string ext = std::string(".") + format;
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "shapes" / ("a" + ext)));
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "shapes" / ("shape_1" + ext)));
    EXPECT_EQ(read_seg(dir / "gt" / "a.seg", 8), c.shapes[0].labels);
    // GLB stores float32 positions; OBJ is read by tinyobjloader, whose number parser is not
    // correctly rounded (a last-bit difference); OFF and PLY are exact.
    const std::string f = format;
    expect_equal_collections(read_collection(dir), c, f == "glb" ? 1e-6 : f == "obj" ? 1e-15 : 0.0);
  }
}

TEST(WriteCollection, LabelsCsvNamesEveryUsedLabel) {
  const auto dir = scratch_dir() / "out";
  write_collection(dir, small_collection(), {});
  const LabelNameTable t = read_label_csv(dir / "labels.csv");
  EXPECT_EQ(t.rows.size(), 4u + 3u);  // a: back, seat, arm rest, quoted; b: back, seat, arm rest
  ASSERT_NE(t.find("a", 3), nullptr);
  EXPECT_EQ(*t.find("a", 3), "seat, left \"A\"");
  ASSERT_NE(t.find("b/../odd", 2), nullptr);
  EXPECT_EQ(*t.find("b/../odd", 2), "arm rest");
  EXPECT_EQ(t.find("a", 4), nullptr);  // "unused" is only in the manifest
}

TEST(WriteCollection, ExistingFolderNeedsForceAndNothingPartialIsLeft) {
  const auto root = scratch_dir();
  const auto dir = root / "out";
  std::filesystem::create_directories(dir);
  testing::write_file(dir, "keep.txt", "x");
  EXPECT_THROW(write_collection(dir, small_collection(), {}), UsageError);
  EXPECT_TRUE(std::filesystem::exists(dir / "keep.txt"));
  CollectionWriteOptions o;
  o.force = true;
  write_collection(dir, small_collection(), o);
  EXPECT_FALSE(std::filesystem::exists(dir / "keep.txt"));
  Collection bad = small_collection();
  bad.shapes[1].labels[0] = 9;  // not in the label set
  EXPECT_THROW(write_collection(root / "bad", bad, {}), UsageError);
  EXPECT_EQ(testing::list_dir(root), (std::vector<std::string>{"out"}));
  EXPECT_THROW(parse_mesh_format("stl"), UsageError);
}

}  // namespace
}  // namespace partsynth

namespace partsynth {
namespace {

TEST(WriteCollection, ManifestComponentFilesAreChecked) {
  const auto dir = testing::scratch_dir() / "out";
  CollectionWriteOptions o;
  o.format = MeshFormat::off;
  write_collection(dir, small_collection(), o);
  testing::write_file(dir / "components", "a.seg", "0\n0\n0\n-1\n1\n1\n1\n1\n");
  testing::expect_input_error([&] { read_collection(dir); }, "components/a.seg", "line 4",
                              "component -1 is negative");
  testing::write_file(dir / "components", "a.seg", "0\n0\n0\n0\n1\n1\n1\n8\n");
  testing::expect_input_error([&] { read_collection(dir); }, "components/a.seg", "line 8",
                              "component 8 is not below the face count 8");
  testing::write_file(dir / "components", "a.seg", "0\n0\n");
  testing::expect_input_error([&] { read_collection(dir); }, "components/a.seg", "",
                              "has 2 labels but the mesh has 8 faces");
}

}  // namespace
}  // namespace partsynth

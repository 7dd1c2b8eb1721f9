#include "partsynth/io/collection_reader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "io_test_util.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/write_obj.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;
using testing::expect_input_error;
using testing::scratch_dir;
using testing::write_file;

/// A closed tetrahedron as OFF text (4 faces), shifted by `dx`.
std::string tet_off(double dx = 0) {
  std::string s = "OFF\n4 4 0\n";
  for (auto [x, y, z] : {std::tuple{0., 0., 0.}, {1., 0., 0.}, {0., 1., 0.}, {0., 0., 1.}})
    s += std::to_string(x + dx) + " " + std::to_string(y) + " " + std::to_string(z) + "\n";
  return s + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}

std::vector<std::string> names_of(const Collection& c) {
  std::vector<std::string> out;
  for (const Shape& s : c.shapes) out.push_back(s.name);
  return out;
}

/// Label names of a shape's faces.
std::vector<std::string> face_label_names(const Collection& c, const Shape& s) {
  std::vector<std::string> out;
  for (int f = 0; f < s.num_faces(); ++f)
    out.push_back(s.labels[f] < 0 ? "-" : c.labels.names[static_cast<size_t>(s.labels[f])]);
  return out;
}

TEST(CollectionReader, ShapesAndGtFolderSortedNumerically) {
  auto dir = scratch_dir() / "chairs";
  fs::create_directories(dir / "shapes");
  fs::create_directories(dir / "gt");
  write_file(dir / "shapes", "10.off", tet_off());
  write_file(dir / "shapes", "2.off", tet_off());
  write_file(dir / "shapes", "1.off", tet_off());
  write_file(dir / "shapes", "b.off", tet_off());
  write_file(dir / "shapes", "notes.txt", "not a mesh");
  write_file(dir / "gt", "10.seg", "3\n3\n2\n2\n");
  write_file(dir / "gt", "2.seg", "1\n1\n2\n2\n");
  write_file(dir / "gt", "1.seg", "2\n2\n2\n-1\n");

  auto entries = list_collection(dir);
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].name, "1");
  EXPECT_EQ(entries[0].labels, dir / "gt" / "1.seg");
  EXPECT_EQ(entries[3].name, "b");
  EXPECT_TRUE(entries[3].labels.empty());

  Collection c = read_collection(dir);
  EXPECT_EQ(c.family, "chairs");
  EXPECT_EQ(names_of(c), (std::vector<std::string>{"1", "2", "10", "b"}));
  // Names are the raw numbers, added in shape order, raw labels ascending.
  EXPECT_EQ(c.labels.names, (std::vector<std::string>{"2", "1", "3"}));
  EXPECT_EQ(face_label_names(c, c.shapes[0]), (std::vector<std::string>{"2", "2", "2", "-"}));
  EXPECT_EQ(face_label_names(c, c.shapes[2]), (std::vector<std::string>{"3", "3", "2", "2"}));
  EXPECT_FALSE(c.shapes[3].fully_labeled());
  EXPECT_EQ(c.shapes[3].labels, Eigen::VectorXi::Constant(4, -1));
  EXPECT_EQ(c.shapes[1].source_path, (dir / "shapes" / "2.off").string());
}

TEST(CollectionReader, SideBySideFilesAndNamesFromOurObj) {
  auto dir = scratch_dir();
  write_obj(dir / "7.obj", testing::two_tets(), testing::three_labels());
  write_file(dir, "3.off", tet_off());
  write_file(dir, "3.seg", "0\n0\n1\n1\n");
  Progress progress("import", 2);
  Collection c = read_collection(dir, {}, &progress);
  EXPECT_EQ(names_of(c), (std::vector<std::string>{"3", "7"}));
  EXPECT_EQ(c.labels.names, (std::vector<std::string>{"0", "1", "back", "seat", "arm rest"}));
  EXPECT_EQ(face_label_names(c, c.shapes[1]),
            (std::vector<std::string>{"back", "back", "seat", "seat", "arm rest", "arm rest",
                                      "arm rest", "arm rest"}));
  EXPECT_EQ(c.shapes[1].component_names, (std::vector<std::string>{"left", "right"}));
}

TEST(CollectionReader, CsvMergesInconsistentNumberings) {
  auto dir = scratch_dir();
  write_file(dir, "1.off", tet_off());
  write_file(dir, "1.seg", "1\n1\n2\n3\n");
  write_file(dir, "2.off", tet_off());
  write_file(dir, "2.seg", "3\n3\n2\n1\n");
  auto csv = write_file(
      dir, "labels.csv",
      "shape,label,name\n1,1,back\n1,2,seat\n1,3,legs\n2,1,legs\n2,2,seat\n2,3,back\n9,1,x\n");
  Collection c = read_collection(dir, ImportOptions{csv});
  EXPECT_EQ(c.labels.names, (std::vector<std::string>{"back", "seat", "legs"}));
  EXPECT_EQ(face_label_names(c, c.shapes[0]),
            (std::vector<std::string>{"back", "back", "seat", "legs"}));
  EXPECT_EQ(face_label_names(c, c.shapes[1]),
            (std::vector<std::string>{"back", "back", "seat", "legs"}));
}

TEST(CollectionReader, CsvWithoutRowForARawLabel) {
  auto dir = scratch_dir();
  write_file(dir, "1.off", tet_off());
  write_file(dir, "1.seg", "1\n1\n4\n4\n");
  auto csv = write_file(dir, "labels.csv", "shape,label,name\n1,1,back\n");
  expect_input_error([&] { read_collection(dir, ImportOptions{csv}); }, "labels.csv",
                     "shape '1' label 4", "no row for this label, which 2 faces of");
  auto bad = write_file(dir, "bad.csv", "shape,label,name\n1,one,back\n");
  expect_input_error([&] { read_collection(dir, ImportOptions{bad}); }, "bad.csv", "line 2",
                     "label 'one'");
  auto nohead = write_file(dir, "nohead.csv", "1,1,back\n");
  expect_input_error([&] { read_collection(dir, ImportOptions{nohead}); }, "nohead.csv", "line 1",
                     "header");
}

TEST(CollectionReader, ManifestWithLabelListAndColors) {
  auto dir = scratch_dir();
  fs::create_directories(dir / "meshes");
  write_file(dir / "meshes", "tet.off", tet_off());
  write_file(dir / "meshes", "tet.seg", "0\n1\n1\n2\n");
  write_file(dir / "meshes", "other.off", tet_off(3));
  write_file(dir / "meshes", "other.seg", "2\n2\n2\n2\n");
  auto manifest = write_file(dir, "collection.json", R"({
    "family": "stools",
    "labels": [{"name": "seat", "color": [1, 0, 0]}, {"name": "legs"}, "rung"],
    "shapes": [
      {"name": "b", "mesh": "meshes/other.off", "labels": "meshes/other.seg"},
      {"name": "a", "mesh": "meshes/tet.off", "labels": "meshes/tet.seg"},
      {"mesh": "meshes/tet.off"}
    ]})");
  auto entries = list_collection(manifest);
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].mesh, dir / "meshes" / "other.off");
  EXPECT_EQ(entries[2].name, "tet");
  Collection c = read_collection(manifest);
  EXPECT_EQ(c.family, "stools");
  EXPECT_EQ(names_of(c), (std::vector<std::string>{"b", "a", "tet"}));
  EXPECT_EQ(c.labels.names, (std::vector<std::string>{"seat", "legs", "rung"}));
  EXPECT_EQ(c.labels.colors[0], (Color{1, 0, 0}));
  EXPECT_EQ(c.labels.colors[1], palette_color(1));
  EXPECT_EQ(face_label_names(c, c.shapes[0]),
            (std::vector<std::string>{"rung", "rung", "rung", "rung"}));
  EXPECT_EQ(face_label_names(c, c.shapes[1]),
            (std::vector<std::string>{"seat", "legs", "legs", "rung"}));
  EXPECT_EQ(c.shapes[2].labels, Eigen::VectorXi::Constant(4, -1));
  EXPECT_DOUBLE_EQ(c.shapes[0].mesh.V(1, 0), 4.0);
}

TEST(CollectionReader, FolderWithManifestJsonUsesIt) {
  auto dir = scratch_dir() / "exported";
  fs::create_directories(dir / "shapes");
  fs::create_directories(dir / "gt");
  write_obj(dir / "shapes" / "s.obj", testing::two_tets(), testing::three_labels());
  write_file(dir / "gt", "s.seg", "0\n0\n1\n1\n2\n2\n2\n2\n");
  write_file(dir, "manifest.json",
             R"({"generator": "test", "labels": [{"name": "back"}, {"name": "seat"},
    {"name": "arm rest"}], "shapes": [{"name": "s", "mesh": "shapes/s.obj", "labels": "gt/s.seg"}]})");
  Collection c = read_collection(dir);
  EXPECT_EQ(c.family, "exported");
  EXPECT_EQ(c.labels.names, testing::three_labels().names);
  EXPECT_EQ(c.shapes[0].labels, testing::two_tets().labels);
}

TEST(CollectionReader, ManifestCsvOverridesLabelList) {
  auto dir = scratch_dir();
  write_file(dir, "t.off", tet_off());
  write_file(dir, "t.seg", "0\n0\n1\n1\n");
  write_file(dir, "names.csv", "shape,label,name\nt,0,top\nt,1,bottom\n");
  auto manifest =
      write_file(dir, "m.json", R"({"labels": ["x", "y"], "label_names_csv": "names.csv",
                                               "shapes": [{"mesh": "t.off", "labels": "t.seg"}]})");
  Collection c = read_collection(manifest);
  EXPECT_EQ(c.labels.names, (std::vector<std::string>{"x", "y", "top", "bottom"}));
  EXPECT_EQ(face_label_names(c, c.shapes[0]),
            (std::vector<std::string>{"top", "top", "bottom", "bottom"}));
}

TEST(CollectionReader, ManifestLabelOutOfRange) {
  auto dir = scratch_dir();
  write_file(dir, "t.off", tet_off());
  write_file(dir, "t.seg", "0\n0\n5\n1\n");
  auto manifest = write_file(
      dir, "m.json", R"({"labels": ["x", "y"], "shapes": [{"mesh": "t.off", "labels": "t.seg"}]})");
  expect_input_error([&] { read_collection(manifest); }, "t.seg", "",
                     "raw label 5 (1 faces) but the manifest lists only 2 labels");
}

TEST(CollectionReader, ManifestErrors) {
  auto dir = scratch_dir();
  write_file(dir, "t.off", tet_off());
  auto check = [&](const std::string& name, const std::string& json, const std::string& element,
                   const std::string& problem) {
    auto p = write_file(dir, name, json);
    expect_input_error([&] { list_collection(p); }, name, element, problem);
  };
  check("syntax.json", "{\n  \"shapes\": [\n    {\"mesh\": \"t.off\",}\n  ]\n}\n", "line 3",
        "invalid JSON");
  check("array.json", "[1, 2]", "", "the manifest must be a JSON object");
  check("noshapes.json", R"({"family": "x"})", "shapes", "needs a non-empty array \"shapes\"");
  check("nomesh.json", R"({"shapes": [{"mesh": "t.off"}, {"name": "b"}]})", "shapes[1]",
        "missing \"mesh\"");
  check("dup.json", R"({"shapes": [{"mesh": "t.off"}, {"mesh": "sub/t.obj"}]})", "shapes[1]",
        "duplicate shape name 't' (also shapes[0])");
  check("color.json",
        R"({"labels": [{"name": "a", "color": [2, 0, 0]}], "shapes": [{"mesh": "t.off"}]})",
        "labels[0]", "color must be an array [r, g, b] of numbers in [0, 1]");
  check("duplabel.json", R"({"labels": ["a", "a"], "shapes": [{"mesh": "t.off"}]})", "labels[1]",
        "duplicate label name 'a'");
  check("family.json", R"({"family": 3, "shapes": [{"mesh": "t.off"}]})", "family",
        "must be a string");
  // A manifest entry whose mesh is missing fails when reading, naming the mesh.
  auto p = write_file(dir, "missing.json", R"({"shapes": [{"mesh": "nope.off"}]})");
  EXPECT_EQ(list_collection(p).size(), 1u);
  expect_input_error([&] { read_collection(p); }, "nope.off", "",
                     "cannot open file: No such file or directory");
}

TEST(CollectionReader, FolderErrors) {
  auto dir = scratch_dir();
  expect_input_error([&] { list_collection(dir / "nowhere"); }, "nowhere", "",
                     "cannot open file: No such file or directory");
  fs::create_directories(dir / "empty");
  write_file(dir / "empty", "readme.txt", "x");
  expect_input_error([&] { list_collection(dir / "empty"); }, "empty", "",
                     "no mesh files (.off, .obj, .ply, .stl, .glb, .gltf) found");
  fs::create_directories(dir / "dup");
  write_file(dir / "dup", "1.off", tet_off());
  write_file(dir / "dup", "1.ply", "ply\n");
  expect_input_error([&] { list_collection(dir / "dup"); }, "dup", "",
                     "two mesh files for shape '1'");
  fs::create_directories(dir / "count");
  write_file(dir / "count", "1.off", tet_off());
  write_file(dir / "count", "1.seg", "1\n2\n");
  expect_input_error([&] { read_collection(dir / "count"); }, "1.seg", "",
                     "has 2 labels but the mesh has 4 faces");
}

TEST(CollectionReader, MeshProblemsAreWarnings) {
  auto dir = scratch_dir();
  write_file(dir, "d.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 1 2\n3 0 1 3\n3 2 1 0\n");
  testing::WarningCapture warnings;
  Collection c = read_collection(dir);
  ASSERT_EQ(c.shapes.size(), 1u);
  ASSERT_EQ(warnings.messages.size(), 2u);
  EXPECT_NE(warnings.messages[0].find("d.off: 1 degenerate (zero-area) face(s) (first: face 1)"),
            std::string::npos)
      << warnings.messages[0];
  EXPECT_NE(warnings.messages[1].find("d.off: 1 duplicate face(s) (first: face 2)"),
            std::string::npos)
      << warnings.messages[1];
}

/// Face count announced in an OFF header ("nv nf ne" on line 2).
int off_header_faces(const fs::path& p) {
  std::ifstream in(p);
  std::string magic;
  int nv = 0, nf = 0;
  in >> magic >> nv >> nf;
  return nf;
}

TEST(CollectionReader, RealCosegChairs) {
  const fs::path root = testing::datasets_dir() / "coseg-chairs";
  PARTSYNTH_REQUIRE_DATASET(root);
  Collection c = read_collection(root, ImportOptions{root / "labels.csv"});
  ASSERT_EQ(c.shapes.size(), 23u);
  EXPECT_EQ(std::set<std::string>(c.labels.names.begin(), c.labels.names.end()),
            (std::set<std::string>{"back", "seat", "legs"}));
  EXPECT_EQ(c.labels.size(), 3);
  EXPECT_EQ(names_of(c).front(), "0");
  EXPECT_EQ(names_of(c).back(), "110");
  int min_faces = 1 << 30, max_faces = 0;
  for (const Shape& s : c.shapes) {
    EXPECT_TRUE(s.fully_labeled()) << s.name;
    EXPECT_EQ(s.num_faces(), off_header_faces(root / "shapes" / (s.name + ".off"))) << s.name;
    EXPECT_EQ(s.num_components(), 1)
        << s.name << ": the README says shapes are single connected surfaces";
    min_faces = std::min(min_faces, s.num_faces());
    max_faces = std::max(max_faces, s.num_faces());
  }
  EXPECT_EQ(min_faces, 1328);
  EXPECT_EQ(max_faces, 31456);
  // Shapes 101-110 number their labels 1 = legs, 2 = seat, 3 = back.
  const auto i101 = c.find("101");
  ASSERT_TRUE(i101.has_value());
  const Shape& s101 = c.shapes[static_cast<size_t>(*i101)];
  const Eigen::VectorXi raw = read_seg(root / "gt" / "101.seg", s101.num_faces());
  int checked = 0;
  for (int f = 0; f < s101.num_faces(); ++f)
    if (raw[f] == 1) {
      ASSERT_EQ(c.labels.names[static_cast<size_t>(s101.labels[f])], "legs") << "face " << f;
      ++checked;
    }
  EXPECT_GT(checked, 0);
  // ...and shape 1 (ids 0-24) has 1 = back.
  const Shape& s1 = c.shapes[static_cast<size_t>(*c.find("1"))];
  const Eigen::VectorXi raw1 = read_seg(root / "gt" / "1.seg", s1.num_faces());
  for (int f = 0; f < s1.num_faces(); ++f)
    if (raw1[f] == 1) {
      ASSERT_EQ(c.labels.names[static_cast<size_t>(s1.labels[f])], "back") << "face " << f;
    }
}

}  // namespace
}  // namespace partsynth

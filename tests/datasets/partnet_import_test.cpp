// PartNet folders built in code from the built-in chairs: labels at a depth or by a mapping,
// one component per leaf part, anno ids as shape names, and the malformed cases.
#include <gtest/gtest.h>

#include "dataset_layout_util.h"
#include "partsynth/core/error.h"
#include "partsynth/io/partnet_reader.h"

namespace partsynth {
namespace {

using testing::scratch_dir;
using testing::write_text;

/// Faces per (label name) over a collection.
std::map<std::string, long> faces_per_label(const Collection& c) {
  std::map<std::string, long> out;
  for (const Shape& s : c.shapes)
    for (int f = 0; f < s.num_faces(); ++f)
      if (s.labels[f] >= 0) ++out[c.labels.names[static_cast<size_t>(s.labels[f])]];
  return out;
}

TEST(PartNetImport, LabelsAtDepthOneAndComponentsPerLeaf) {
  const auto dir = scratch_dir();
  const Collection chairs = testing::small_chairs();
  testing::write_partnet(dir, chairs);
  const DatasetCollection d = read_partnet(dir, {});
  const Collection& c = d.collection;
  ASSERT_EQ(c.shapes.size(), chairs.shapes.size());
  EXPECT_EQ(c.family, "Chair");
  std::map<std::string, long> expected;
  for (const auto& [name, n] : faces_per_label(chairs)) expected["chair_" + name] = n;
  EXPECT_EQ(faces_per_label(c), expected);
  for (size_t i = 0; i < chairs.shapes.size(); ++i) {
    const Shape &got = c.shapes[i], &src = chairs.shapes[i];
    EXPECT_EQ(got.name, std::to_string(100 + i));
    EXPECT_EQ(got.num_faces(), src.num_faces());
    EXPECT_EQ(got.num_components(), src.num_components());
    // Every leaf is one component whose faces carry its depth-1 ancestor's label.
    for (int f = 0; f < got.num_faces(); ++f) {
      const std::string& comp = got.component_names[static_cast<size_t>(got.components[f])];
      const std::string label = c.labels.names[static_cast<size_t>(got.labels[f])];
      ASSERT_EQ(comp.rfind("chair/" + label + "/", 0), 0u) << comp << " " << label;
    }
    EXPECT_EQ(d.meta.at("shape/" + got.name + "/shapenet_model_id"), "m" + std::to_string(i));
    EXPECT_EQ(d.meta.at("shape/" + got.name + "/partnet_category"), "Chair");
  }
}

TEST(PartNetImport, DeeperLevelAndMapping) {
  const auto dir = scratch_dir();
  const Collection chairs = testing::small_chairs(2);
  testing::write_partnet(dir / "data", chairs);
  PartNetOptions o;
  o.level = 2;
  const Collection leaves = read_partnet(dir / "data", o).collection;
  std::set<std::string> names(leaves.labels.names.begin(), leaves.labels.names.end());
  EXPECT_TRUE(names.count("leg")) << "leg_0, leg_1 ... are one label 'leg' at depth 2";
  EXPECT_FALSE(names.count("chair_legs"));
  write_text(dir / "map.csv", "path,label\nchair/chair_legs,support\nchair/chair_seat/seat,seat\n");
  o.mapping = dir / "map.csv";
  const Collection mapped = read_partnet(dir / "data", o).collection;
  EXPECT_EQ(mapped.labels.names, (std::vector<std::string>{"seat", "support"}));
  std::map<std::string, long> source = faces_per_label(chairs);
  std::map<std::string, long> expected = {{"support", source["legs"]}, {"seat", source["seat"]}};
  EXPECT_EQ(faces_per_label(mapped), expected);
  long unlabeled = 0;
  for (const Shape& s : mapped.shapes)
    for (int f = 0; f < s.num_faces(); ++f) unlabeled += s.labels[f] < 0;
  EXPECT_EQ(unlabeled, source["back"] + source["arm"]);  // no row covers them
  // The category filter (case-insensitive) and one annotation folder on its own.
  PartNetOptions chair_only;
  chair_only.category = "chair";
  EXPECT_EQ(read_partnet(dir / "data", chair_only).collection.shapes.size(), 2u);
  chair_only.category = "Table";
  testing::expect_input_error([&] { read_partnet(dir / "data", chair_only); }, "data", "",
                              "no PartNet annotation of category 'Table'");
  EXPECT_EQ(read_partnet(dir / "data" / "101", {}).collection.shapes.at(0).name, "101");
}

TEST(PartNetImport, MalformedCasesNameFileAndElement) {
  const auto dir = scratch_dir();
  testing::write_partnet(dir, testing::small_chairs(1));
  const auto hierarchy = dir / "100" / "result_after_merging.json";
  PartNetOptions deep;
  deep.level = 3;
  testing::expect_input_error([&] { read_partnet(dir, deep); }, "result_after_merging.json",
                              "--level 3", "no part at depth 3: the hierarchy is 2 levels deep");
  // A missing obj named in the hierarchy.
  std::filesystem::remove(dir / "100" / "objs" / "p0.obj");
  try {
    read_partnet(dir, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), hierarchy.string());
    EXPECT_EQ(e.element().rfind("node chair/chair_", 0), 0u) << e.what();
    EXPECT_EQ(e.problem(), "objs/p0.obj (named in \"objs\") does not exist");
  }
  write_text(hierarchy, R"([{"name": "chair", "children": [{"name": "chair_seat", "objs": []}]}])");
  testing::expect_input_error([&] { read_partnet(dir, {}); }, "result_after_merging.json",
                              "node chair/chair_seat", "a leaf part without meshes");
  write_text(hierarchy, R"([{"name": "chair", "children": [{"text": "x", "objs": ["p1"]}]}])");
  testing::expect_input_error([&] { read_partnet(dir, {}); }, "result_after_merging.json",
                              "node chair", "missing \"name\"");
  write_text(hierarchy, R"([{"name": "chair", "objs": ["../../etc/passwd"]}])");
  testing::expect_input_error([&] { read_partnet(dir, {}); }, "result_after_merging.json",
                              "node chair", "is not a plain file name");
  write_text(hierarchy, R"([{"name": "chair", "children": [{"name": "a", "objs": ["p1"]},
                                                        {"name": "b", "objs": ["p1"]}]}])");
  testing::expect_input_error([&] { read_partnet(dir, {}); }, "result_after_merging.json",
                              "node chair/b", "obj 'p1' also belongs to the leaf chair/a");
  write_text(dir / "bad.csv", "path,name\nchair,x\n");
  PartNetOptions mapped;
  mapped.mapping = dir / "bad.csv";
  testing::expect_input_error([&] { read_partnet(dir, mapped); }, "bad.csv", "line 1",
                              "expected the header line 'path,label'");
  testing::expect_input_error([&] { read_partnet(dir / "100" / "objs", {}); }, "objs", "",
                              "no PartNet annotations found");
}

}  // namespace
}  // namespace partsynth

namespace partsynth {
namespace {

TEST(PartNetImport, PartNetLevelFilesAsMapping) {
  const auto dir = testing::scratch_dir();
  const Collection chairs = testing::small_chairs(2);
  testing::write_partnet(dir / "data", chairs);
  // The format of PartNet's stats/after_merging2_label_ids/<Category>-level-N.txt.
  testing::write_text(dir / "Chair-level-2.txt",
                      "3 chair/chair_legs/leg leaf\n4 chair/chair_legs/pedestal leaf\n"
                      "7 chair/chair_seat subcomponents\n");
  PartNetOptions o;
  o.mapping = dir / "Chair-level-2.txt";
  const Collection c = read_partnet(dir / "data", o).collection;
  for (const std::string& name : c.labels.names)
    EXPECT_TRUE(name == "leg" || name == "pedestal" || name == "chair_seat") << name;
  EXPECT_TRUE(c.labels.find("chair_seat").has_value());
  testing::write_text(dir / "bad.txt", "3 chair/chair_back leaf extra\n");
  o.mapping = dir / "bad.txt";
  testing::expect_input_error([&] { read_partnet(dir / "data", o); }, "bad.txt", "line 1",
                              "expected '<id> <path> [<kind>]'");
}

}  // namespace
}  // namespace partsynth

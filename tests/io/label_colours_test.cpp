// Labels visible in other tools: PLY face colours as standard properties, OBJ materials in a
// .mtl, OFF face colours with the labels in a .seg beside it.
#include <tiny_obj_loader.h>

#include <gtest/gtest.h>

#include <sstream>

#include "io_test_util.h"
#include "partsynth/io/off_reader.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/write_mesh_file.h"
#include "partsynth/io/write_obj.h"
#include "partsynth/io/write_ply.h"

namespace partsynth {
namespace {

using testing::scratch_dir;

/// The byte colour of label l of `labels` (grey for -1), packed 0xRRGGBB.
int packed(const LabelSet& labels, int l) {
  const auto b = color_bytes(label_color(labels, l));
  return b[0] << 16 | b[1] << 8 | b[2];
}

/// A PLY reader as a viewer implements it, independent of partsynth's: the header's elements
/// and property types, then binary little-endian records read by those types. Returns the
/// face colours from the properties named red, green and blue.
std::vector<int> viewer_face_colours(const std::string& ply) {
  std::istringstream in(ply);
  std::string line;
  struct Prop {
    std::string type, count_type, name;
  };
  std::vector<std::pair<std::pair<std::string, long>, std::vector<Prop>>> elements;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream t(line);
    std::string kw;
    t >> kw;
    if (kw == "element") {
      std::string name;
      long n;
      t >> name >> n;
      elements.push_back({{name, n}, {}});
    } else if (kw == "property") {
      Prop p;
      t >> p.type;
      if (p.type == "list") t >> p.count_type >> p.type;
      t >> p.name;
      elements.back().second.push_back(p);
    }
  }
  const auto size = [](const std::string& type) -> size_t {
    if (type == "uchar" || type == "char") return 1;
    if (type == "short" || type == "ushort") return 2;
    if (type == "double") return 8;
    return 4;
  };
  size_t pos = static_cast<size_t>(in.tellg());
  std::vector<int> colours;
  for (const auto& [head, props] : elements)
    for (long i = 0; i < head.second; ++i) {
      int rgb[3] = {-1, -1, -1};
      for (const Prop& p : props) {
        if (!p.count_type.empty()) {
          const auto n = static_cast<unsigned char>(ply[pos]);
          pos += size(p.count_type) + n * size(p.type);
          continue;
        }
        for (int k = 0; k < 3; ++k)
          if (p.name ==
              std::array<const char*, 3>{"red", "green", "blue"}[static_cast<size_t>(k)]) {
            EXPECT_EQ(p.type, "uchar") << "colour channels are uchar, as viewers expect";
            rgb[k] = static_cast<unsigned char>(ply[pos]);
          }
        pos += size(p.type);
      }
      if (head.first == "face") colours.push_back(rgb[0] << 16 | rgb[1] << 8 | rgb[2]);
    }
  EXPECT_EQ(pos, ply.size()) << "the records fill the body exactly";
  return colours;
}

TEST(LabelColours, PlyFaceColoursAreStandardProperties) {
  const auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels[3] = -1;
  LabelSet labels = testing::three_labels();
  labels.colors[1] = {1.0f, 0.5f, 0.0f};
  write_ply(dir / "c.ply", s, labels);
  const std::string ply = testing::slurp(dir / "c.ply");
  EXPECT_NE(ply.find("element face 8\nproperty list uchar int vertex_indices\nproperty int label\n"
                     "property int component\nproperty uchar red\nproperty uchar green\n"
                     "property uchar blue\nend_header\n"),
            std::string::npos);
  const std::vector<int> colours = viewer_face_colours(ply);
  ASSERT_EQ(colours.size(), 8u);
  for (int f = 0; f < 8; ++f)
    EXPECT_EQ(colours[static_cast<size_t>(f)], packed(labels, s.labels[f])) << f;
  EXPECT_EQ(colours[2], 0xFF8000);  // label 1 = (1, 0.5, 0): 0.5 * 255 rounds to 128
  EXPECT_EQ(colours[3], packed(labels, -1));
  // partsynth's own reader gets the same colours back.
  EXPECT_EQ(read_mesh_file(dir / "c.ply").face_colors, colours);
}

TEST(LabelColours, ObjMaterialsPerLabelInAnMtl) {
  const auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels[7] = -1;
  const LabelSet labels = testing::three_labels();
  write_obj(dir / "t.obj", s, labels);
  const std::string obj = testing::slurp(dir / "t.obj");
  EXPECT_NE(obj.find("\nmtllib t.mtl\n"), std::string::npos);
  EXPECT_NE(obj.find("\ng part_0_back\nusemtl back\n"), std::string::npos);
  EXPECT_NE(obj.find("usemtl arm_rest\n"), std::string::npos);  // blanks become '_'
  // tinyobjloader, loading the .mtl as a viewer does: one material per label with its colour,
  // every face's material = its label.
  tinyobj::ObjReaderConfig config;
  config.mtl_search_path = dir.string();
  tinyobj::ObjReader reader;
  ASSERT_TRUE(reader.ParseFromFile((dir / "t.obj").string(), config)) << reader.Error();
  std::map<std::string, int> material;
  for (size_t i = 0; i < reader.GetMaterials().size(); ++i)
    material[reader.GetMaterials()[i].name] = static_cast<int>(i);
  ASSERT_EQ(material.size(), 4u);  // back, seat, arm_rest, unlabeled
  for (int l = -1; l < labels.size(); ++l) {
    const std::string name = token_name(label_display_name(labels, l));
    ASSERT_TRUE(material.count(name)) << name;
    const auto& m = reader.GetMaterials()[static_cast<size_t>(material[name])];
    const Color c = label_color(labels, l);
    for (int k = 0; k < 3; ++k)
      EXPECT_FLOAT_EQ(static_cast<float>(m.diffuse[k]), c[static_cast<size_t>(k)]);
  }
  // Faces in file order are grouped by part; the partsynth reader restores the original order
  // and keeps each face's material.
  const MeshFile back = read_mesh_file(dir / "t.obj");
  EXPECT_EQ(back.shape.labels, s.labels);
  for (int f = 0; f < 8; ++f)
    EXPECT_EQ(back.material_names[static_cast<size_t>(back.face_materials[static_cast<size_t>(f)])],
              token_name(label_display_name(labels, s.labels[f])))
        << f;
}

TEST(LabelColours, OffWithFaceColoursAndSeg) {
  const auto dir = scratch_dir();
  const Shape s = testing::two_tets();
  const LabelSet labels = testing::three_labels();
  write_mesh_file(dir / "t.off", s, labels);
  EXPECT_EQ(testing::list_dir(dir), (std::vector<std::string>{"t.off", "t.seg"}));
  const std::string off = testing::slurp(dir / "t.off");
  EXPECT_EQ(off.rfind("OFF\n8 8 0\n", 0), 0u);
  const auto c0 = color_bytes(label_color(labels, 0));
  EXPECT_NE(off.find("\n3 0 2 1 " + std::to_string(c0[0]) + " " + std::to_string(c0[1]) + " " +
                     std::to_string(c0[2]) + "\n"),
            std::string::npos);
  const MeshFile m = read_off(dir / "t.off");
  EXPECT_EQ(m.shape.mesh.V, s.mesh.V);  // shortest round-trip text: exact
  EXPECT_EQ(m.shape.mesh.F, s.mesh.F);
  EXPECT_EQ(read_seg(dir / "t.seg", 8), s.labels);
}

}  // namespace
}  // namespace partsynth

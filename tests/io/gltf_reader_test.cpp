#include "partsynth/io/gltf_reader.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "io_test_util.h"

namespace partsynth {
namespace {

using nlohmann::json;
using testing::expect_input_error;
using testing::put;
using testing::scratch_dir;
using testing::write_file;

/// Pack glTF JSON text and its binary buffer into GLB bytes.
std::string make_glb_text(std::string js, std::string bin) {
  while (js.size() % 4) js += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out;
  put<uint32_t>(out, 0x46546C67u);
  put<uint32_t>(out, 2);
  put<uint32_t>(out,
                static_cast<uint32_t>(12 + 8 + js.size() + (bin.empty() ? 0 : 8 + bin.size())));
  put<uint32_t>(out, static_cast<uint32_t>(js.size()));
  put<uint32_t>(out, 0x4E4F534Au);
  out += js;
  if (!bin.empty()) {
    put<uint32_t>(out, static_cast<uint32_t>(bin.size()));
    put<uint32_t>(out, 0x004E4942u);
    out += bin;
  }
  return out;
}

/// Pack a glTF JSON document and its binary buffer into GLB bytes.
std::string make_glb(const json& doc, std::string bin) { return make_glb_text(doc.dump(), bin); }

/// A scene exercising transforms, instancing, strips, mirroring, u16 indices and point primitives.
/// Buffer: [0,36) triangle positions, [36,42) u16 indices (+2 pad), [44,92) strip positions.
struct TestScene {
  json doc;
  std::string bin;
};

TestScene make_scene(float nan_at = 0, uint16_t last_index = 2, int position_type = 5126) {
  TestScene t;
  for (float x : {0.f, 0.f, 0.f, 1.f, nan_at, 0.f, 0.f, 1.f, 0.f}) put<float>(t.bin, x);
  for (uint16_t i : {uint16_t(0), uint16_t(1), last_index, uint16_t(0)}) put<uint16_t>(t.bin, i);
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 1.f, 1.f, 0.f}) put<float>(t.bin, x);
  const double h = std::sqrt(0.5);
  t.doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0, 3, 4}}}}},
      {"nodes",
       {{{"name", "root"}, {"translation", {10, 0, 0}}, {"scale", {2, 2, 2}}, {"children", {1, 2}}},
        {{"name", "tri"}, {"mesh", 0}, {"rotation", {0, 0, h, h}}},
        {{"name", "strip"},
         {"mesh", 1},
         {"matrix", {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}},
        {{"name", "points"}, {"mesh", 2}},
        {{"mesh", 0}}}},
      {"meshes",
       {{{"name", "triangle"},
         {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}},
        {{"primitives", {{{"attributes", {{"POSITION", 2}}}, {"mode", 5}}}}},
        {{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", 0}}}}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", position_type}, {"count", 3}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}},
        {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}},
        {{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 48}}}},
      {"buffers", {{{"byteLength", t.bin.size()}}}}};
  return t;
}

void expect_scene(const MeshFile& m) {
  const Shape& s = m.shape;
  ASSERT_EQ(s.mesh.V.rows(), 10);
  Eigen::MatrixXd V(10, 3);
  V << 10, 0, 0, 10, 2, 0, 8, 0, 0,          // "tri": T(10,0,0) S(2) Rz(90)
      10, 0, 0, 8, 0, 0, 10, 2, 0, 8, 2, 0,  // "strip": T S mirror-x
      0, 0, 0, 1, 0, 0, 0, 1, 0;             // unnamed instance of the triangle, identity
  EXPECT_LE((s.mesh.V - V).cwiseAbs().maxCoeff(), 1e-12) << s.mesh.V;
  Eigen::MatrixXi F(4, 3);
  F << 0, 1, 2, 3, 5, 4, 5, 6, 4, 7, 8, 9;  // strip triangles flipped back by the mirror
  EXPECT_EQ(s.mesh.F, F);
  Eigen::VectorXi comps(4);
  comps << 0, 1, 1, 2;
  EXPECT_EQ(s.components, comps);
  EXPECT_EQ(s.component_names, (std::vector<std::string>{"tri", "strip", "triangle"}));
  EXPECT_FALSE(m.has_labels);
  EXPECT_EQ(s.labels, Eigen::VectorXi::Constant(4, -1));
}

TEST(GltfReader, GlbWithTransformsStripsAndInstances) {
  testing::WarningCapture warnings;
  TestScene t = make_scene();
  auto p = write_file(scratch_dir(), "scene.glb", make_glb(t.doc, t.bin));
  MeshFile m = read_gltf(p);
  expect_scene(m);
  EXPECT_EQ(m.shape.name, "scene");
  ASSERT_EQ(warnings.messages.size(), 1u);
  EXPECT_NE(warnings.messages[0].find("skipped 1 point/line primitive"), std::string::npos)
      << warnings.messages[0];
}

std::string base64(const std::string& bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = static_cast<uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size())
      v |= static_cast<uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 2]);
    out += abc[v >> 18 & 63];
    out += abc[v >> 12 & 63];
    out += i + 1 < bytes.size() ? abc[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? abc[v & 63] : '=';
  }
  return out;
}

TEST(GltfReader, GltfWithDataUriBuffer) {
  testing::WarningCapture warnings;
  TestScene t = make_scene();
  t.doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(t.bin);
  expect_scene(read_gltf(write_file(scratch_dir(), "scene.GLTF", t.doc.dump(2))));
}

TEST(GltfReader, ExternalBufferUriIsRefusedWithoutOpeningIt) {
  // A file beside the .gltf would have been read before: it must not be now.
  auto dir = scratch_dir();
  TestScene t = make_scene();
  t.doc["buffers"][0]["uri"] = "scene data.bin";
  write_file(dir, "scene data.bin", t.bin);
  expect_input_error([&] { read_gltf(write_file(dir, "scene.gltf", t.doc.dump())); }, "scene.gltf",
                     "buffer 0", "external URI refused");
}

TEST(GltfReader, GlbBufferUriToPasswdIsRefusedAndNeverEchoed) {
  // The upload attack: a GLB whose buffer points at ../../etc/passwd with the file's size.
  TestScene t = make_scene();
  t.doc["buffers"] = {{{"byteLength", t.bin.size()}},
                      {{"uri", "../../etc/passwd"}, {"byteLength", 1}}};
  t.doc["bufferViews"][0]["buffer"] = 1;
  const auto p = write_file(scratch_dir(), "upload.glb", make_glb(t.doc, t.bin));
  try {
    read_gltf(p);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.element(), "buffer 1");
    EXPECT_NE(what.find("external URI refused"), std::string::npos) << what;
    EXPECT_EQ(what.find("passwd"), std::string::npos) << what;
    EXPECT_EQ(what.find("/etc"), std::string::npos) << what;
    EXPECT_EQ(what, p.string() +
                        ": buffer 1: external URI refused (only data: URIs and the "
                        "GLB's own binary chunk are read)");
    std::error_code ec;
    const auto size = std::filesystem::file_size("/etc/passwd", ec);
    if (!ec) {
      EXPECT_EQ(what.find(std::to_string(size)), std::string::npos) << what;
    }
  }
}

TEST(GltfReader, ExternalImageUriIsRefused) {
  TestScene t = make_scene();
  t.doc["images"] = {{{"uri", "/etc/hostname"}}};
  expect_input_error(
      [&] { read_gltf(write_file(scratch_dir(), "img.glb", make_glb(t.doc, t.bin))); }, "img.glb",
      "image 0", "external URI refused");
}

TEST(GltfReader, DeeplyNestedExtrasAreRefused) {
  // 100,000 levels inside a node's extras: tinygltf has no limit, the reader checks first.
  TestScene t = make_scene();
  std::string js = t.doc.dump();
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  js.insert(js.find("{\"name\":\"tri\"") + 1, "\"extras\":" + deep + ",");
  expect_input_error(
      [&] { read_gltf(write_file(scratch_dir(), "deep.glb", make_glb_text(js, t.bin))); },
      "deep.glb", "", "nested deeper than 64 levels");
  // The same document as .gltf text.
  expect_input_error([&] { read_gltf(write_file(scratch_dir(), "deep.gltf", js)); }, "deep.gltf",
                     "", "nested deeper than 64 levels");
}

TEST(GltfReader, NodeDagInstancedBillionsOfTimesIsRefusedQuickly) {
  // Node k has node k+1 twice as children: 2^40 paths to the triangle at the bottom.
  TestScene t = make_scene();
  json nodes = json::array();
  for (int k = 0; k < 40; ++k) nodes.push_back({{"children", {k + 1, k + 1}}});
  nodes.push_back({{"mesh", 0}});
  t.doc["nodes"] = nodes;
  t.doc["scenes"][0]["nodes"] = {0};
  const auto p = write_file(scratch_dir(), "dag.glb", make_glb(t.doc, t.bin));
  const auto start = std::chrono::steady_clock::now();
  try {
    read_gltf(p);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.problem()).find("instances more than 1000000"), std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  // A modest DAG (2^4 instances) is still read: instancing itself is allowed.
  t.doc["nodes"] = json::array();
  for (int k = 0; k < 4; ++k) t.doc["nodes"].push_back({{"children", {k + 1, k + 1}}});
  t.doc["nodes"].push_back({{"mesh", 0}});
  EXPECT_EQ(
      read_gltf(write_file(scratch_dir(), "dag16.glb", make_glb(t.doc, t.bin))).shape.num_faces(),
      16);
}

TEST(GltfReader, NodeCycleIsRefused) {
  TestScene t = make_scene();
  t.doc["nodes"][1]["children"] = {0};  // root -> tri -> root
  expect_input_error(
      [&] { read_gltf(write_file(scratch_dir(), "cycle.glb", make_glb(t.doc, t.bin))); },
      "cycle.glb", "node 0", "the node hierarchy has a cycle");
}

TEST(GltfReader, HugeComponentIdDoesNotAllocateOneNamePerId) {
  // partsynth_component near 2^31 with a name: names_by_component was resized to 2^31 entries.
  TestScene t = make_scene();
  t.doc["scenes"][0]["nodes"] = {1, 4};
  t.doc["nodes"][1]["extras"] = {{"partsynth_component", 2147483000},
                                 {"partsynth_component_name", "big"}};
  t.doc["nodes"][4]["extras"] = {{"partsynth_component", 3}, {"partsynth_component_name", "small"}};
  MeshFile m = read_gltf(write_file(scratch_dir(), "bigcomp.glb", make_glb(t.doc, t.bin)));
  Eigen::VectorXi comps(2);
  comps << 1, 0;  // renumbered in id order: 3 -> 0, 2147483000 -> 1
  EXPECT_EQ(m.shape.components, comps);
  EXPECT_EQ(m.shape.component_names, (std::vector<std::string>{"small", "big"}));
  EXPECT_EQ(m.shape.num_components(), 2);
}

TEST(GltfReader, CoordinatesBeyondTheRangeAreRefused) {
  // float positions cannot hold -5e303, a node scale can.
  TestScene t = make_scene();
  t.doc["scenes"][0]["nodes"] = {4};
  t.doc["nodes"][4]["scale"] = {-5e300, 1, 1};
  expect_input_error(
      [&] { read_gltf(write_file(scratch_dir(), "far.glb", make_glb(t.doc, t.bin))); }, "far.glb",
      "vertex 1", "coordinate -5e+300 is outside the accepted range [-1e12, 1e12]");
}

TEST(GltfReader, LabelNameWithBidiOverrideIsRefused) {
  TestScene t = make_scene();
  t.doc["scenes"][0]["nodes"] = {1};
  t.doc["nodes"][1]["extras"] = {{"partsynth_label", "seat\u202Etfel"}};
  expect_input_error(
      [&] { read_gltf(write_file(scratch_dir(), "rtl.glb", make_glb(t.doc, t.bin))); }, "rtl.glb",
      "label 0", "bidirectional formatting character U+202E");
}

TEST(GltfReader, PartNodeNamesGiveLabels) {
  TestScene t = make_scene();
  t.doc["scenes"][0]["nodes"] = {1, 4};
  t.doc["nodes"][1]["name"] = "part_0_seat";
  t.doc["nodes"][4]["name"] = "part_1_legs";
  auto p = write_file(scratch_dir(), "named.glb", make_glb(t.doc, t.bin));
  MeshFile m = read_gltf(p);
  EXPECT_TRUE(m.has_labels);
  EXPECT_EQ(m.raw_label_names, (std::vector<std::string>{"seat", "legs"}));
  Eigen::VectorXi labels(2);
  labels << 0, 1;
  EXPECT_EQ(m.shape.labels, labels);
}

TEST(GltfReader, NoScenesMeansAllRootNodes) {
  TestScene t = make_scene();
  t.doc.erase("scenes");
  t.doc.erase("scene");
  testing::WarningCapture warnings;
  MeshFile m = read_gltf(write_file(scratch_dir(), "noscene.glb", make_glb(t.doc, t.bin)));
  EXPECT_EQ(m.shape.num_faces(), 4);
}

TEST(GltfReader, BadInput) {
  auto dir = scratch_dir();
  testing::WarningCapture warnings;
  {
    TestScene t = make_scene(0, 5);
    auto p = write_file(dir, "oob.glb", make_glb(t.doc, t.bin));
    expect_input_error([&] { read_gltf(p); }, "oob.glb", "accessor 1",
                       "index 5 at position 2 out of range (the POSITION accessor has 3 vertices)");
  }
  {
    TestScene t = make_scene(std::numeric_limits<float>::infinity());
    auto p = write_file(dir, "inf.glb", make_glb(t.doc, t.bin));
    expect_input_error([&] { read_gltf(p); }, "inf.glb", "accessor 0",
                       "vertex 1 has a non-finite coordinate");
  }
  {
    TestScene t = make_scene(0, 2, 5123);
    auto p = write_file(dir, "ushort.glb", make_glb(t.doc, t.bin));
    expect_input_error([&] { read_gltf(p); }, "ushort.glb", "accessor 0", "POSITION must be FLOAT");
  }
  {
    TestScene t = make_scene();
    t.doc["scenes"][0]["nodes"] = {3};
    auto p = write_file(dir, "points.glb", make_glb(t.doc, t.bin));
    expect_input_error([&] { read_gltf(p); }, "points.glb", "", "the file has no triangles");
  }
  {
    TestScene t = make_scene();
    t.doc["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");
    t.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 0;
    auto p = write_file(dir, "nopos.glb", make_glb(t.doc, t.bin));
    expect_input_error([&] { read_gltf(p); }, "nopos.glb", "mesh 0 primitive 0",
                       "has no POSITION attribute");
  }
  {
    TestScene t = make_scene();
    std::string bytes = make_glb(t.doc, t.bin);
    bytes.resize(bytes.size() - 30);
    auto p = write_file(dir, "cut.glb", bytes);
    expect_input_error([&] { read_gltf(p); }, "cut.glb", "", "invalid glTF");
  }
  {
    auto p = write_file(dir, "garbage.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [");
    expect_input_error([&] { read_gltf(p); }, "garbage.gltf", "", "invalid glTF");
  }
  {
    auto p = write_file(dir, "magic.glb", std::string("glTF\x02\0\0\0\x0c\0\0\0", 12));
    expect_input_error([&] { read_gltf(p); }, "magic.glb", "", "invalid glTF");
  }
  expect_input_error([&] { read_gltf(dir / "gone.glb"); }, "gone.glb", "",
                     "cannot open file: No such file or directory");
}

}  // namespace
}  // namespace partsynth

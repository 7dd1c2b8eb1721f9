#include "partsynth/io/write_glb.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "io_test_util.h"
#include "partsynth/io/gltf_reader.h"

namespace partsynth {
namespace {

using testing::scratch_dir;

/// The JSON chunk of a GLB file.
nlohmann::json glb_json(const std::string& bytes) {
  uint32_t len;
  std::memcpy(&len, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, len));
}

TEST(WriteGlb, RoundTripRestoresLabelsNamesAndComponents) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels[7] = -1;
  const LabelSet labels = testing::three_labels();
  write_glb(dir / "out.glb", s, labels);
  MeshFile m = read_gltf(dir / "out.glb");
  testing::expect_same_geometry(m.shape, s, 1e-6);  // float32 positions
  EXPECT_EQ(m.shape.mesh.V.cast<float>(), s.mesh.V.cast<float>());
  EXPECT_EQ(m.shape.labels, s.labels);
  EXPECT_TRUE(m.has_labels);
  EXPECT_EQ(m.raw_label_names, labels.names);
  EXPECT_EQ(m.shape.components, s.components);
  EXPECT_EQ(m.shape.component_names, s.component_names);
  EXPECT_EQ(m.shape.name, "out");
}

/// two_tets() with parts interleaved in the face order (as in real segmentations).
Shape interleaved() {
  Shape s = testing::two_tets();
  s.labels << 1, -1, 1, 0, 2, 0, 2, -1;
  return s;
}

TEST(WriteGlb, InterleavedPartsKeepFaceOrder) {
  auto dir = scratch_dir();
  const Shape s = interleaved();
  write_glb(dir / "mix.glb", s, testing::three_labels());
  const nlohmann::json j = glb_json(testing::slurp(dir / "mix.glb"));
  ASSERT_TRUE(j["extras"]["partsynth"].contains("face_order_buffer_view"));
  MeshFile m = read_gltf(dir / "mix.glb");
  testing::expect_same_geometry(m.shape, s, 1e-6);
  EXPECT_EQ(m.shape.labels, s.labels);
  EXPECT_EQ(m.shape.components, s.components);
  // A corrupted order (not a permutation) is an InputError naming the buffer view.
  std::string bytes = testing::slurp(dir / "mix.glb");
  const int view = j["extras"]["partsynth"]["face_order_buffer_view"];
  uint32_t json_len;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  const size_t offset = 20 + json_len + 8 + j["bufferViews"][view]["byteOffset"].get<size_t>();
  const uint32_t dup = 0;
  std::memcpy(bytes.data() + offset + 4, &dup, 4);  // two faces claim original index 0
  testing::write_file(dir, "badorder.glb", bytes);
  testing::expect_input_error([&] { read_gltf(dir / "badorder.glb"); }, "badorder.glb",
                              "bufferView " + std::to_string(view),
                              "bad partsynth face order: not a permutation");
  // Contiguous parts need no recorded order.
  write_glb(dir / "plain.glb", testing::two_tets(), testing::three_labels());
  EXPECT_FALSE(glb_json(testing::slurp(dir / "plain.glb"))["extras"]["partsynth"].contains(
      "face_order_buffer_view"));
}

TEST(WriteGlb, LayoutMaterialsAndSceneExtras) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels[7] = -1;
  LabelSet labels = testing::three_labels();
  labels.colors[1] = {0.25f, 0.5f, 1.0f};
  GlbOptions opt;
  opt.scene_extras = {{"provenance", {{"source", "unit test"}, {"faces", {1, 2, 3}}}}};
  write_glb(dir / "out.glb", s, labels, opt);
  const std::string bytes = testing::slurp(dir / "out.glb");
  ASSERT_GE(bytes.size(), 20u);
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  uint32_t total;
  std::memcpy(&total, bytes.data() + 8, 4);
  EXPECT_EQ(total, bytes.size());
  const nlohmann::json j = glb_json(bytes);
  EXPECT_EQ(j["scenes"][0]["extras"], opt.scene_extras);
  ASSERT_EQ(j["materials"].size(), 4u);  // 3 labels + unlabeled
  EXPECT_EQ(j["materials"][1]["name"], "seat");
  EXPECT_EQ(j["materials"][1]["pbrMetallicRoughness"]["baseColorFactor"],
            nlohmann::json({0.25, 0.5, 1.0, 1.0}));
  EXPECT_EQ(j["materials"][3]["name"], "unlabeled");
  // Root node + one node per part: (c0,l0) (c0,l1) (c1,l2) (c1,unlabeled).
  ASSERT_EQ(j["nodes"].size(), 5u);
  EXPECT_EQ(j["nodes"][0]["name"], "two_tets");
  EXPECT_EQ(j["nodes"][0]["children"], nlohmann::json({1, 2, 3, 4}));
  EXPECT_EQ(j["nodes"][3]["name"], "part_2_arm_rest");
  EXPECT_EQ(j["nodes"][3]["extras"]["partsynth_label"], "arm rest");
  EXPECT_EQ(j["nodes"][4]["name"], "part_3_unlabeled");
  EXPECT_EQ(j["meshes"][3]["primitives"][0]["material"], 3);
  EXPECT_EQ(j["accessors"][0]["min"], nlohmann::json({0.0, 0.0, -2.75}));
  EXPECT_EQ(j["accessors"][0]["max"], nlohmann::json({4.5, 1.0, 1.0}));
  EXPECT_EQ(j["meshes"][0]["primitives"][0]["attributes"]["NORMAL"], 1);
  const int ia = j["meshes"][0]["primitives"][0]["indices"];
  EXPECT_EQ(j["accessors"][ia]["componentType"], 5125);
}

TEST(WriteGlb, WithoutNormals) {
  auto dir = scratch_dir();
  GlbOptions opt;
  opt.normals = false;
  write_glb(dir / "n.glb", testing::two_tets(), testing::three_labels(), opt);
  const nlohmann::json j = glb_json(testing::slurp(dir / "n.glb"));
  EXPECT_FALSE(j["meshes"][0]["primitives"][0]["attributes"].contains("NORMAL"));
  EXPECT_EQ(read_gltf(dir / "n.glb").shape.num_faces(), 8);
}

TEST(WriteGlb, InvalidShapeThrowsAndWritesNothing) {
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.components[2] = -1;
  EXPECT_THROW(write_glb(dir / "bad.glb", s, testing::three_labels()), UsageError);
  EXPECT_TRUE(testing::list_dir(dir).empty());
}

/// Exit status of the Khronos validator on `file`; its output goes to `log`.
int run_validator(const std::filesystem::path& file, const std::filesystem::path& log) {
  const std::filesystem::path src = PARTSYNTH_SOURCE_DIR;
  const std::string cmd = "node '" + (src / "tools" / "validate-gltf.mjs").string() + "' '" +
                          file.string() + "' > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

TEST(WriteGlb, KhronosValidatorAcceptsOutputAndRejectsCorruption) {
  const std::filesystem::path src = PARTSYNTH_SOURCE_DIR;
  if (!std::filesystem::exists(src / "node_modules" / "gltf-validator"))
    FAIL() << "the Khronos glTF validator is not installed ("
           << (src / "node_modules" / "gltf-validator") << " is missing): run `make deps`";
  if (std::system("command -v node > /dev/null 2>&1") != 0)
    FAIL() << "node (Node.js) is not on PATH: run `make deps`";
  auto dir = scratch_dir();
  Shape s = testing::two_tets();
  s.labels[7] = -1;
  GlbOptions opt;
  opt.scene_extras = {{"provenance", "test"}};
  write_glb(dir / "ok.glb", s, testing::three_labels(), opt);
  EXPECT_EQ(run_validator(dir / "ok.glb", dir / "ok.log"), 0) << testing::slurp(dir / "ok.log");
  EXPECT_NE(testing::slurp(dir / "ok.log").find("\"numErrors\":0,\"numWarnings\":0"),
            std::string::npos)
      << testing::slurp(dir / "ok.log");
  write_glb(dir / "mix.glb", interleaved(), testing::three_labels(), {nullptr, false});
  EXPECT_EQ(run_validator(dir / "mix.glb", dir / "mix.log"), 0) << testing::slurp(dir / "mix.log");

  // Corrupt the last triangle index (the BIN chunk ends with the indices).
  std::string bytes = testing::slurp(dir / "ok.glb");
  const uint32_t bad = 0xFFFFFFF0u;
  std::memcpy(bytes.data() + bytes.size() - 4, &bad, 4);
  testing::write_file(dir, "bad.glb", bytes);
  EXPECT_NE(run_validator(dir / "bad.glb", dir / "bad.log"), 0) << testing::slurp(dir / "bad.log");
  EXPECT_NE(testing::slurp(dir / "bad.log").find("\"numErrors\""), std::string::npos)
      << testing::slurp(dir / "bad.log");
}

}  // namespace
}  // namespace partsynth

// Export of session shapes (OBJ, PLY, GLB) with labels and provenance; GLB passes the Khronos
// validator.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "../explore/explore_fixtures.h"
#include "partsynth/core/error.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/synth/exchange_part.h"
#include "partsynth/synth/export_session_shape.h"
#include "test_data.h"

namespace partsynth {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A synthesized chair: legs exchanged from another chair.
Session synthesized(std::shared_ptr<const CollectionContext> ctx, int& start, int& donor) {
  start = -1, donor = -1;
  for (int i = 0; i < ctx->num_shapes(); ++i)
    if (testing::parts_with_label(*ctx, i, "legs") == 4) {
      if (start < 0)
        start = i;
      else if (donor < 0)
        donor = i;
    }
  Session s(ctx);
  s.select_shape(start);
  s.select_edge("legs", "seat");
  exchange_part(s, donor);
  return s;
}

TEST(Export, GlbCarriesProvenanceInNodeExtrasAndValidates) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  int start, donor;
  Session s = synthesized(ctx, start, donor);
  const auto dir = testing::scratch_dir();
  const auto file = dir / "chair.glb";
  export_session_shape(file, s.shape(), *ctx);
  ASSERT_TRUE(std::filesystem::exists(file));
  // Only the output is left in the folder (the unpatched writer output is removed).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);

  // Read back: labels and parts survive.
  const MeshFile back = read_mesh_file(file);
  EXPECT_EQ(back.shape.num_faces(), s.shape().mesh().num_faces());
  EXPECT_TRUE(back.has_labels);

  // Node extras: every part node names its sources; the runs cover the node's triangles.
  const std::string glb = slurp(file);
  uint32_t json_len;
  std::memcpy(&json_len, glb.data() + 12, 4);
  const nlohmann::json doc = nlohmann::json::parse(glb.substr(20, json_len));
  std::set<std::string> sources;
  int part_nodes = 0;
  for (const auto& node : doc["nodes"]) {
    if (!node.contains("mesh")) continue;
    ++part_nodes;
    ASSERT_TRUE(node["extras"].contains("partsynth_provenance")) << node.dump();
    long faces = 0;
    for (const auto& run : node["extras"]["partsynth_provenance"]) {
      sources.insert(run[0].get<std::string>());
      faces += run[3].get<long>();
    }
    const int mesh = node["mesh"];
    const int acc = doc["meshes"][mesh]["primitives"][0]["indices"];
    EXPECT_EQ(faces * 3, doc["accessors"][acc]["count"].get<long>());
  }
  EXPECT_EQ(part_nodes, s.shape().num_parts());
  EXPECT_EQ(sources, (std::set<std::string>{ctx->shapes[start].name, ctx->shapes[donor].name}));
  EXPECT_EQ(doc["scenes"][0]["extras"]["partsynth_provenance"]["sources"].size(), 2u);

  if (std::system("node --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "node not installed";
  const std::string cmd = "cd '" + std::string(PARTSYNTH_SOURCE_DIR) +
                          "' && node tools/validate-gltf.mjs '" + file.string() + "' >'" +
                          (dir / "validator.txt").string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << slurp(dir / "validator.txt");
}

TEST(Export, ObjAndPlyKeepLabelsAndProvenanceComments) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  int start, donor;
  Session s = synthesized(ctx, start, donor);
  const auto dir = testing::scratch_dir();
  for (const char* name : {"chair.obj", "chair.ply"}) {
    const auto file = dir / name;
    export_session_shape(file, s.shape(), *ctx);
    const MeshFile back = read_mesh_file(file);
    ASSERT_EQ(back.shape.num_faces(), s.shape().mesh().num_faces()) << name;
    // Label names travel with the file; per-face labels match.
    for (int f = 0; f < back.shape.num_faces(); f += 97) {
      const int raw = back.shape.labels[f];
      ASSERT_GE(raw, 0);
      EXPECT_EQ(back.raw_label_names[raw], ctx->labels.names[s.shape().geometry->labels[f]])
          << name;
    }
    const std::string text = slurp(file);
    EXPECT_NE(text.find("partsynth-provenance"), std::string::npos) << name;
    EXPECT_NE(text.find(ctx->shapes[donor].name), std::string::npos) << name;
    EXPECT_EQ(back.shape.num_components(), s.shape().num_parts()) << name;
  }
}

TEST(Export, UnknownExtensionWritesNothing) {
  const auto ctx = testing::sample_context(sample::Family::chairs, 60);
  Session s(ctx);
  s.select_shape(0);
  const auto dir = testing::scratch_dir();
  EXPECT_THROW(export_session_shape(dir / "chair.stl", s.shape(), *ctx), UsageError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace partsynth

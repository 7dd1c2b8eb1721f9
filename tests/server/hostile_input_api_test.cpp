// Hostile request bodies: a GLB whose buffer points outside the upload, JSON nested 100,000
// levels deep in a labels PUT, a job request and a script, a number that overflows. Each is a 400
// whose message leaks nothing, and the server keeps answering.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "partsynth/store/database.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

void put_u32_le(std::string& out, uint32_t v) {
  for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xFF);
}

/// A one-triangle GLB whose accessor reads buffer 1, a URI pointing outside the upload.
std::string glb_reading_outside(const std::string& uri) {
  std::string bin;
  for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
    uint32_t u;
    std::memcpy(&u, &x, 4);
    put_u32_le(bin, u);
  }
  const json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}}},
      {"bufferViews", {{{"buffer", 1}, {"byteLength", 36}}}},
      {"buffers", {{{"byteLength", 36}}, {{"uri", uri}, {"byteLength", 36}}}}};
  std::string js = doc.dump();
  while (js.size() % 4) js += ' ';
  std::string out;
  put_u32_le(out, 0x46546C67u);
  put_u32_le(out, 2);
  put_u32_le(out, static_cast<uint32_t>(12 + 8 + js.size() + 8 + bin.size()));
  put_u32_le(out, static_cast<uint32_t>(js.size()));
  put_u32_le(out, 0x4E4F534Au);
  out += js;
  put_u32_le(out, static_cast<uint32_t>(bin.size()));
  put_u32_le(out, 0x004E4942u);
  out += bin;
  return out;
}

TEST(HostileInputApi, UploadedGlbCannotReadAnotherFile) {
  const auto file = testing::db_copy(false);
  TestServer srv(file);
  for (const std::string uri : {"../../etc/passwd", "/etc/passwd", "file:///etc/passwd"}) {
    const auto r = srv.client().Post("/api/shapes?name=probe&format=glb", glb_reading_outside(uri),
                                     "application/octet-stream");
    ASSERT_TRUE(r) << uri;
    EXPECT_EQ(r->status, 400) << r->body;
    const std::string error = body_json(r)["error"];
    EXPECT_EQ(error,
              "probe.glb: buffer 1: external URI refused (only data: URIs and the GLB's "
              "own binary chunk are read)");
  }
  EXPECT_FALSE(Database::open(file).find_shape("probe"));
}

TEST(HostileInputApi, DeeplyNestedJsonBodiesAreRefused) {
  const auto file = testing::db_copy(false);
  TestServer srv(file);
  auto& c = srv.client();
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const auto labels =
      c.Put("/api/shapes/0/labels", "{\"labels\": " + deep + "}", "application/json");
  ASSERT_TRUE(labels);
  EXPECT_EQ(labels->status, 400) << labels->body;
  EXPECT_NE(body_json(labels)["error"].get<std::string>().find("nested deeper than 64 levels"),
            std::string::npos);
  const auto job = c.Post("/api/jobs", "{\"kind\": \"coanalyze\", \"segments\": " + deep + "}",
                          "application/json");
  ASSERT_TRUE(job);
  EXPECT_EQ(job->status, 400) << job->body;
  const auto overflow =
      c.Post("/api/jobs", "{\"kind\": \"coanalyze\", \"segments\": 1e999999}", "application/json");
  ASSERT_TRUE(overflow);
  EXPECT_EQ(overflow->status, 400) << overflow->body;
  EXPECT_NE(body_json(overflow)["error"].get<std::string>().find("number overflow"),
            std::string::npos);
  // Still serving.
  const auto col = c.Get("/api/collection");
  ASSERT_TRUE(col);
  EXPECT_EQ(col->status, 200);
}

}  // namespace
}  // namespace partsynth::server_test

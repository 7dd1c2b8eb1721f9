// Bad requests get JSON errors with the documented statuses (docs/API.md "Conventions") and never
// stop the server; static files are a whitelist (nothing outside web/ and three.js is served).
#include <gtest/gtest.h>

#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

/// The status of a response, after checking its body is a JSON error with that status.
int error_status(const httplib::Result& r) {
  EXPECT_TRUE(r);
  if (!r) return -1;
  const json j = body_json(r);
  EXPECT_EQ(j["status"], r->status) << r->body;
  EXPECT_TRUE(j["error"].is_string() && !j["error"].get<std::string>().empty()) << r->body;
  return r->status;
}

TEST(Robustness, BadStepRequests) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const std::string id = body_json(c.Post("/api/sessions"))["session"];
  const std::string steps = "/api/sessions/" + id + "/steps";
  EXPECT_EQ(error_status(c.Post(steps.c_str(), "{\"op\": \"select_shape\", ", "application/json")),
            400);
  EXPECT_EQ(error_status(c.Post(steps.c_str(), "", "application/json")), 400);
  EXPECT_EQ(error_status(post_json(c, steps, {{"op", "fly"}})), 400);
  EXPECT_EQ(error_status(post_json(c, steps, {{"op", "select_shape"}, {"shap", "chairs_0001"}})),
            400);
  EXPECT_EQ(error_status(post_json(c, steps, {{"op", "set_parameters"}, {"values", "high"}})), 400);
  EXPECT_EQ(error_status(post_json(c, steps, {{"op", "export"}, {"path", "/tmp/x.glb"}})), 400);
  EXPECT_EQ(error_status(post_json(c, steps, {{"steps", 3}})), 400);
  EXPECT_EQ(error_status(post_json(c, steps, json::array({1, 2}))), 400);
  const auto bad_op = body_json(post_json(c, steps, {{"op", "fly"}}));
  EXPECT_NE(bad_op["error"].get<std::string>().find("unknown operation 'fly'"), std::string::npos);
  // A valid step still works afterwards; a step the engine rejects is 422.
  EXPECT_EQ(post_json(c, steps, {{"op", "select_shape"}, {"shape", "chairs_0001"}})->status, 200);
  EXPECT_EQ(error_status(post_json(c, steps, {{"op", "select_edge"}, {"edge", "legs:back"}})), 422);

  // Over 1 MiB of JSON: 413.
  json big = {{"op", "select_shape"}, {"shape", std::string(size_t{2} << 20, 'a')}};
  EXPECT_EQ(error_status(post_json(c, steps, big)), 413);
  EXPECT_EQ(
      error_status(post_json(c, "/api/labels", {{"name", std::string(size_t{1} << 21, 'x')}})),
      413);
  // Unknown sessions, shapes and jobs: 404.
  EXPECT_EQ(error_status(c.Get("/api/sessions/00000000000000000000000000000000")), 404);
  EXPECT_EQ(error_status(post_json(c, "/api/sessions/nope/steps", {{"op", "undo"}})), 404);
  EXPECT_EQ(error_status(c.Get("/api/sessions/nope/mesh")), 404);
  EXPECT_EQ(error_status(c.Get("/api/sessions/nope/export?format=glb")), 404);
  EXPECT_EQ(error_status(c.Get("/api/shapes/999/mesh")), 404);
  EXPECT_EQ(error_status(c.Get("/api/jobs/nope")), 404);
  EXPECT_EQ(error_status(c.Get("/api/nothing")), 404);
  // Wrong methods: 405 with Allow.
  const auto del = c.Delete("/api/collection");
  EXPECT_EQ(error_status(del), 405);
  EXPECT_EQ(del->get_header_value("Allow"), "GET");
  EXPECT_EQ(error_status(c.Put("/api/sessions", "{}", "application/json")), 405);
  EXPECT_EQ(error_status(c.Get(steps.c_str())), 405);
  EXPECT_EQ(error_status(c.Post("/api/shapes/0/mesh", "", "application/json")), 405);
  // A session without a shape has no mesh yet.
  const std::string other = body_json(c.Post("/api/sessions"))["session"];
  EXPECT_EQ(error_status(c.Get(("/api/sessions/" + other + "/mesh").c_str())), 409);
  // Jobs: unknown kind; a coanalyze job with a bad field is refused before it starts (this
  // database is shared: a job must not run on it).
  EXPECT_EQ(error_status(post_json(c, "/api/jobs", {{"kind", "dance"}})), 400);
  EXPECT_EQ(error_status(post_json(c, "/api/jobs", {{"kind", "coanalyze"}, {"segments", 0}})), 400);
  EXPECT_FALSE(srv.server().state().jobs.running());
  // Still alive.
  EXPECT_EQ(c.Get("/api/collection")->status, 200);
}

TEST(Robustness, StaticFilesAreAWhitelist) {
  TestServer srv(testing::sample_db(true));
  auto& c = srv.client();
  const auto index = c.Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(index->body.find("<html"), std::string::npos);
  EXPECT_EQ(c.Get("/index.html")->body, index->body);
  // With the Accept-Encoding Chromium sends: the answer must still come uncompressed.
  const auto three = c.Get("/node_modules/three/build/three.module.js",
                           httplib::Headers{{"Accept-Encoding", "gzip, deflate, br"}});
  ASSERT_TRUE(three);
  EXPECT_EQ(three->status, 200);
  EXPECT_EQ(three->get_header_value("Content-Type"), "application/javascript; charset=utf-8");
  // Served uncompressed (see mime_type): httplib would brotli-compress exact
  // "application/javascript".
  EXPECT_FALSE(three->has_header("Content-Encoding"));
  const auto addon = c.Get("/node_modules/three/examples/jsm/controls/OrbitControls.js");
  ASSERT_TRUE(addon);
  EXPECT_EQ(addon->status, 200);
  for (const char* path :
       {"/../CMakeLists.txt", "/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2fetc%2fpasswd",
        "/node_modules/gltf-validator/package.json", "/node_modules/three/package.json",
        "/node_modules/three/build/../package.json", "/web/../README.md", "/web/index.html",
        "//etc/passwd", "/etc/passwd", "/js/../../README.md", "/%2Fetc%2Fpasswd", "/.git/config",
        "/node_modules/three/examples/jsm/../../../../CMakeLists.txt"}) {
    const auto r = c.Get(path);
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 404) << path;
    EXPECT_EQ(r->body.find("root:"), std::string::npos) << path;
    EXPECT_EQ(r->body.find("cmake_minimum_required"), std::string::npos) << path;
  }
}

}  // namespace
}  // namespace partsynth::server_test

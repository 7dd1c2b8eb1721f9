// Remix jobs (docs/API.md "Remix"): run as a job with progress, then remix.json, thumbnails and
// GLBs of the kept shapes; a kept shape's script opens in a session to the same GLB.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

TEST(RemixApi, JobKeepsShapesServesThumbnailsAndOpensThemAsSessions) {
  TestServer srv(testing::db_copy(true));
  auto& c = srv.client();
  EXPECT_EQ(post_json(c, "/api/jobs", {{"kind", "remix"}, {"count", 0}})->status, 400);
  EXPECT_EQ(post_json(c, "/api/jobs", {{"kind", "remix"}, {"colour", 1}})->status, 400);
  EXPECT_EQ(post_json(c, "/api/jobs", {{"kind", "remix"}, {"relations", {"legs"}}})->status, 400);
  const auto start = post_json(c, "/api/jobs", {{"kind", "remix"}, {"count", 2}, {"seed", 4}});
  ASSERT_EQ(start->status, 202) << start->body;
  const std::string job = body_json(start)["job"];
  json status;
  double last = 0.0;
  for (int i = 0; i < 6000; ++i) {
    status = body_json(c.Get(("/api/jobs/" + job).c_str()));
    EXPECT_GE(status["progress"].get<double>(), last);
    last = status["progress"];
    if (status["state"] != "running") break;
    // Not served before the job is done (it may finish between the two requests).
    if (c.Get(("/api/remix/" + job).c_str())->status != 409) {
      EXPECT_EQ(body_json(c.Get(("/api/jobs/" + job).c_str()))["state"], "done");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(status["state"], "done") << status;
  EXPECT_EQ(c.Get("/api/remix/0123abcd")->status, 404);
  const json doc = body_json(c.Get(("/api/remix/" + job).c_str()));
  ASSERT_EQ(doc["shapes"].size(), 2u);
  const json& s = doc["shapes"][0];
  const std::string name = s["name"];
  const auto png = c.Get(("/api/remix/" + job + "/thumbs/" + name + ".png").c_str());
  ASSERT_EQ(png->status, 200);
  EXPECT_EQ(png->body.substr(1, 3), "PNG");
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(c.Get(("/api/remix/" + job + "/thumbs/index.png").c_str())->status, 404);
  const auto glb = c.Get(("/api/remix/" + job + "/" + name + ".glb").c_str());
  ASSERT_EQ(glb->status, 200);
  // Keep editing as a session: the script's steps, then the session exports the same bytes.
  const std::string id = body_json(c.Post("/api/sessions"))["session"];
  const auto run =
      post_json(c, "/api/sessions/" + id + "/steps", {{"steps", s["script"]["steps"]}});
  ASSERT_EQ(run->status, 200) << run->body;
  const auto exported = c.Get(("/api/sessions/" + id + "/export?format=glb").c_str());
  ASSERT_EQ(exported->status, 200);
  EXPECT_EQ(exported->body, glb->body);
}

}  // namespace
}  // namespace partsynth::server_test

// Analyze jobs (docs/API.md "Jobs"): they run on their own thread while the server keeps
// answering, and swap the reloaded collection context in when done.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

TEST(JobsApi, AnalyzeJobRunsWhileTheServerAnswers) {
  TestServer srv(testing::db_copy(false));
  auto& c = srv.client();
  EXPECT_EQ(body_json(c.Get("/api/collection"))["analyzed"], false);
  const auto start = post_json(c, "/api/jobs", {{"kind", "analyze"}});
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  const std::string job = body_json(start)["job"];
  EXPECT_EQ(job.size(), 32u);

  bool saw_running = false, answered_while_running = false;
  double last_progress = 0.0;
  json status;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (std::chrono::steady_clock::now() < deadline) {
    status = body_json(c.Get(("/api/jobs/" + job).c_str()));
    ASSERT_EQ(status["job"], job);
    EXPECT_EQ(status["kind"], "analyze");
    const double progress = status["progress"];
    EXPECT_GE(progress, 0.0);
    EXPECT_LE(progress, 1.0);
    EXPECT_GE(progress, last_progress) << "progress went back";  // real, monotone fractions
    last_progress = progress;
    if (status["state"] != "running") break;
    if (!saw_running) {
      saw_running = true;
      // A second job while one runs: 409; the collection is still answered.
      EXPECT_EQ(post_json(c, "/api/jobs", {{"kind", "analyze"}})->status, 409);
      const auto col = c.Get("/api/collection");
      answered_while_running = col && col->status == 200;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(status["state"], "done") << status;
  EXPECT_EQ(status["progress"], 1.0);
  EXPECT_EQ(status["error"], "");
  if (saw_running) {
    EXPECT_TRUE(answered_while_running);
  }
  const json col = body_json(c.Get("/api/collection"));
  EXPECT_EQ(col["analyzed"], true);
  EXPECT_FALSE(col["relations"].empty());
  // Now sessions work.
  const auto s = c.Post("/api/sessions");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, 201);
}

TEST(JobsApi, SessionsMoveToTheNewContextWhenTheySelectAShape) {
  TestServer srv(testing::db_copy(true));
  auto& c = srv.client();
  const std::string id = body_json(c.Post("/api/sessions"))["session"];
  ASSERT_EQ(post_json(c, "/api/sessions/" + id + "/steps",
                      {{"op", "select_shape"}, {"shape", "chairs_0002"}})
                ->status,
            200);
  // Delete a shape and re-analyze: the session keeps working on its old context ...
  ASSERT_EQ(c.Delete("/api/shapes/0")->status, 200);
  const std::string job = body_json(post_json(c, "/api/jobs", {{"kind", "analyze"}}))["job"];
  json status;
  for (int i = 0; i < 3000; ++i) {
    status = body_json(c.Get(("/api/jobs/" + job).c_str()));
    if (status["state"] != "running") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(status["state"], "done") << status;
  const auto before = srv.server().state().sessions.find(id)->session().collection_ptr();
  EXPECT_NE(before, srv.server().state().collection.context());
  EXPECT_EQ(
      post_json(c, "/api/sessions/" + id + "/steps", {{"op", "select_edge"}, {"edge", "legs:seat"}})
          ->status,
      200);
  EXPECT_EQ(srv.server().state().sessions.find(id)->session().collection().num_shapes(), 30);
  // ... until it selects a shape: then it searches the new collection (29 shapes).
  const auto sel = post_json(c, "/api/sessions/" + id + "/steps",
                             {{"op", "select_shape"}, {"shape", "chairs_0002"}});
  ASSERT_EQ(sel->status, 200) << sel->body;
  const auto& session = srv.server().state().sessions.find(id)->session();
  EXPECT_EQ(session.collection_ptr(), srv.server().state().collection.context());
  EXPECT_EQ(session.collection().num_shapes(), 29);
  EXPECT_EQ(body_json(sel)["state"]["history"], 1);  // a fresh history
}

}  // namespace
}  // namespace partsynth::server_test

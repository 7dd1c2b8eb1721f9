// Cancelling long jobs (DELETE /api/jobs/{id}, docs/API.md "Jobs"): an analyze job stops at the
// engine's next per-shape tick, a coanalyze job at its next step, and the job's writes —
// analyze_database's per-batch results, the co-analysis feature cache — are rolled back: the
// database file holds exactly what it held before.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "partsynth/cli.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

using Clock = std::chrono::steady_clock;

/// Every row of every table of a database file as text, rows sorted: equal for equal contents.
std::string database_dump(const std::filesystem::path& file) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  std::vector<std::string> tables;
  sqlite3_stmt* q = nullptr;
  sqlite3_prepare_v2(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name", -1,
                     &q, nullptr);
  while (sqlite3_step(q) == SQLITE_ROW)
    tables.emplace_back(reinterpret_cast<const char*>(sqlite3_column_text(q, 0)));
  sqlite3_finalize(q);
  std::string dump;
  for (const std::string& t : tables) {
    std::vector<std::string> rows;
    sqlite3_prepare_v2(db, ("SELECT * FROM \"" + t + "\"").c_str(), -1, &q, nullptr);
    while (sqlite3_step(q) == SQLITE_ROW) {
      std::string row;
      for (int c = 0; c < sqlite3_column_count(q); ++c) {
        const void* bytes = sqlite3_column_blob(q, c);
        const int n = sqlite3_column_bytes(q, c);
        row += std::to_string(sqlite3_column_type(q, c)) + ":" +
               std::string(static_cast<const char*>(bytes ? bytes : ""), static_cast<size_t>(n)) +
               "|";
      }
      rows.push_back(std::move(row));
    }
    sqlite3_finalize(q);
    std::sort(rows.begin(), rows.end());
    dump += "table " + t + " (" + std::to_string(rows.size()) + " rows)\n";
    for (const std::string& r : rows) dump += r + "\n";
  }
  sqlite3_close(db);
  return dump;
}

/// Poll job `id` until `done(status)` or it stops running (at most 5 minutes).
json poll_job(httplib::Client& c, const std::string& id,
              const std::function<bool(const json&)>& done) {
  json status;
  const auto deadline = Clock::now() + std::chrono::minutes(5);
  while (Clock::now() < deadline) {
    status = body_json(c.Get(("/api/jobs/" + id).c_str()));
    if (status["state"] != "running" || done(status)) break;
    // 5 ms: well under the server's per-client limit of 300 requests a second (a 429 is no
    // status), and still many reads while the analyze loop runs (0.2-0.4 s in Release).
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status;
}

/// The count k of a job message "...: k/n" (−1 when there is none).
long progress_count(const json& status) {
  const std::string m = status.value("message", "");
  const auto colon = m.rfind(": ");
  const auto slash = m.rfind('/');
  if (colon == std::string::npos || slash == std::string::npos || slash < colon) return -1;
  return std::atol(m.substr(colon + 2, slash - colon - 2).c_str());
}

TEST(JobCancel, AnalyzeStopsMidLoopAndWritesNothing) {
  // 160 shapes: several of analyze_database's batches of 32, whose results it commits per batch.
  // The loop takes 0.2-0.4 s on an idle 2-core machine, so the server reads the job's counter
  // into its status every millisecond (not every 100 ms), and the test sees it past its first
  // batch while it still runs.
  const auto dir = testing::scratch_dir();
  const auto db = dir / "shapes.psdb";
  ASSERT_EQ(cli::run({"--quiet", "sample", "--family", "chairs", "--count", "160", "--seed", "3",
                      "-o", (dir / "chairs").string()}),
            0);
  ASSERT_EQ(cli::run({"--quiet", "import", (dir / "chairs").string(), "-o", db.string()}), 0);
  const std::string before = database_dump(db);
  TestServer srv(
      db, [](server::ServerOptions& o) { o.progress_interval = std::chrono::milliseconds(1); });
  auto& c = srv.client();
  const std::string id = body_json(post_json(c, "/api/jobs", {{"kind", "analyze"}}))["job"];
  // Wait until the loop is past its first batch (its results written inside the job).
  const json mid = poll_job(c, id, [](const json& s) { return progress_count(s) > 32; });
  ASSERT_EQ(mid["state"], "running") << "the job ended before it could be cancelled: " << mid;
  const auto asked = Clock::now();
  const auto cancel = c.Delete(("/api/jobs/" + id).c_str());
  ASSERT_TRUE(cancel);
  EXPECT_EQ(body_json(cancel)["cancel_requested"], true);
  const json end = poll_job(c, id, [](const json&) { return false; });
  const double seconds = std::chrono::duration<double>(Clock::now() - asked).count();
  EXPECT_EQ(end["state"], "cancelled") << end;
  EXPECT_LT(end["progress"].get<double>(), 0.85) << "it ran on to the relations: " << end;
  EXPECT_LT(seconds, 10.0) << "it did not stop at its next tick";
  EXPECT_FALSE(srv.server().state().jobs.running());
  EXPECT_EQ(database_dump(db), before) << "a cancelled job left writes behind";
  // The database is not poisoned: the next job runs to the end and writes its analysis.
  const std::string again = body_json(post_json(c, "/api/jobs", {{"kind", "analyze"}}))["job"];
  EXPECT_EQ(poll_job(c, again, [](const json&) { return false; })["state"], "done");
  EXPECT_NE(database_dump(db), before);
  EXPECT_EQ(body_json(c.Get("/api/collection"))["analyzed"], true);
}

TEST(JobCancel, CoanalyzeStopsAtItsNextStepAndWritesNothing) {
  const auto file = testing::db_copy(true);
  const std::string before = database_dump(file);
  TestServer srv(file);
  auto& c = srv.client();
  const std::string id =
      body_json(post_json(c, "/api/jobs", {{"kind", "coanalyze"}, {"refine", true}}))["job"];
  // Inside the per-shape feature loop, whose results the step caches in the database.
  const json mid = poll_job(c, id, [](const json& s) {
    return s.value("message", "").rfind("features: ", 0) == 0 && progress_count(s) >= 1;
  });
  ASSERT_EQ(mid["state"], "running") << mid;
  c.Delete(("/api/jobs/" + id).c_str());
  const json end = poll_job(c, id, [](const json&) { return false; });
  EXPECT_EQ(end["state"], "cancelled") << end;
  // It stopped when the feature step ended, before the segmentation (0.4 → 0.6).
  EXPECT_LE(end["progress"].get<double>(), 0.4) << end;
  EXPECT_EQ(database_dump(file), before) << "the feature cache the step wrote was not rolled back";
}

}  // namespace
}  // namespace partsynth::server_test

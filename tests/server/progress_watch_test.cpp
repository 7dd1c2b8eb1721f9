// ProgressWatch: an analyze job's progress comes from the engine's Progress counter, read on a
// watcher thread while the job's own thread is busy in the engine.
#include "server/progress_watch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace partsynth::server {
namespace {

using namespace std::chrono_literals;

TEST(ProgressWatch, ReportsPartialCountsWhileTheCounterIsTicked) {
  Progress counter("test", 10, /*visible=*/false);
  std::mutex m;
  std::vector<long> seen;
  ProgressWatch watch(
      counter,
      [&](long count, long total) {
        EXPECT_EQ(total, 10);
        std::lock_guard<std::mutex> lock(m);
        seen.push_back(count);
      },
      5ms);
  counter.tick(4);
  // The watcher reads the counter on its own: wait until it reported 4 of 10.
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (!seen.empty() && seen.back() == 4) break;
    }
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "no report of the partial count";
    std::this_thread::sleep_for(1ms);
  }
  counter.tick(6);
  watch.stop();
  watch.stop();  // idempotent: no second final report
  std::lock_guard<std::mutex> lock(m);
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.back(), 10);  // stop() reports the final count
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 10), 1);
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
}

TEST(ProgressWatch, ReportsOnlyChanges) {
  Progress counter("test", 3, /*visible=*/false);
  int reports = 0;
  {
    ProgressWatch watch(
        counter, [&](long, long) { ++reports; }, 1ms);
    std::this_thread::sleep_for(30ms);  // ~30 wake-ups, one value
  }
  EXPECT_EQ(reports, 2);  // the first read (0) and the final report of stop()
}

}  // namespace
}  // namespace partsynth::server

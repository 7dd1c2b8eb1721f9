// Progress: the counter behind the CLI's bars and the server's job progress is readable from
// other threads while it is ticked.
#include "partsynth/core/progress.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

using namespace partsynth;

TEST(Progress, CountsTicksFromManyThreads) {
  Progress p("test", 4000, /*visible=*/false);
  EXPECT_EQ(p.count(), 0);
  EXPECT_EQ(p.total(), 4000);
  EXPECT_DOUBLE_EQ(p.fraction(), 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&p] {
      for (int i = 0; i < 1000; ++i) p.tick();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(p.count(), 4000);
  EXPECT_DOUBLE_EQ(p.fraction(), 1.0);
}

TEST(Progress, ReaderSeesAMonotoneCountWhileTicking) {
  Progress p("test", 100000, /*visible=*/false);
  std::atomic<bool> stop{false};
  long last = 0;
  bool monotone = true, saw_partial = false;
  std::thread reader([&] {
    while (!stop) {
      const long c = p.count();
      monotone = monotone && c >= last;
      saw_partial = saw_partial || (c > 0 && c < p.total());
      last = c;
    }
  });
  for (int i = 0; i < 100000; ++i) p.tick();
  stop = true;
  reader.join();
  EXPECT_TRUE(monotone);
  EXPECT_EQ(p.count(), 100000);
  EXPECT_GE(last, 0);
  (void)saw_partial;  // scheduling decides whether the reader ran mid-loop
}

TEST(Progress, FractionIsClamped) {
  Progress p("test", 2, /*visible=*/false);
  p.tick(5);
  EXPECT_EQ(p.count(), 5);
  EXPECT_DOUBLE_EQ(p.fraction(), 1.0);
  Progress empty("none", 0, /*visible=*/false);
  EXPECT_DOUBLE_EQ(empty.fraction(), 0.0);
}

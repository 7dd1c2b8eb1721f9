// EncodedMeshCache: entries per collection generation, least recently used eviction beyond the
// byte budget, and nothing kept when building an entry fails.
#include <gtest/gtest.h>

#include <stdexcept>

#include "server/encoded_mesh_cache.h"

namespace partsynth::server_test {
namespace {

using server::EncodedMeshCache;

/// A maker that counts its calls and builds `bytes` bytes named after the index.
struct Maker {
  int calls = 0;
  EncodedMeshCache::Entry operator()(int index, size_t bytes) {
    ++calls;
    return {"shape" + std::to_string(index), std::make_shared<const std::string>(bytes, 'x')};
  }
};

TEST(EncodedMeshCache, KeepsEntriesOfOneGenerationAndDropsThemOnTheNext) {
  EncodedMeshCache cache(1000);
  Maker m;
  EXPECT_EQ(cache.get(1, 3, [&] { return m(3, 100); }).name, "shape3");
  EXPECT_EQ(cache.get(1, 3, [&] { return m(3, 100); }).psm1->size(), 100u);
  EXPECT_EQ(m.calls, 1) << "the second read is served from memory";
  EXPECT_EQ(cache.bytes(), 100u);
  cache.get(2, 3, [&] { return m(3, 50); });
  EXPECT_EQ(m.calls, 2) << "a new generation rebuilds";
  EXPECT_EQ(cache.bytes(), 50u);
  // A request of an older generation (it started before the change) is answered, not kept.
  EXPECT_EQ(cache.get(1, 4, [&] { return m(4, 10); }).name, "shape4");
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(cache.bytes(), 50u);
}

TEST(EncodedMeshCache, EvictsTheLeastRecentlyUsedBeyondTheBudget) {
  EncodedMeshCache cache(300);
  Maker m;
  for (int i : {0, 1, 2}) cache.get(5, i, [&] { return m(i, 100); });
  EXPECT_EQ(cache.bytes(), 300u);
  cache.get(5, 0, [&] { return m(0, 100); });  // 0 is now the most recent: 1 is the oldest
  cache.get(5, 3, [&] { return m(3, 100); });
  EXPECT_EQ(m.calls, 4);
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_EQ(cache.bytes(), 300u);
  cache.get(5, 0, [&] { return m(0, 100); });
  cache.get(5, 2, [&] { return m(2, 100); });
  EXPECT_EQ(m.calls, 4) << "0 and 2 were kept";
  cache.get(5, 1, [&] { return m(1, 100); });
  EXPECT_EQ(m.calls, 5) << "1 was evicted";
  // Larger than the whole budget: answered, not kept, nothing else evicted.
  EXPECT_EQ(cache.get(5, 9, [&] { return m(9, 301); }).psm1->size(), 301u);
  EXPECT_EQ(cache.size(), 3u);
  EXPECT_EQ(cache.bytes(), 300u);
}

TEST(EncodedMeshCache, AFailingBuildKeepsNothing) {
  EncodedMeshCache cache(1000);
  EXPECT_THROW(
      cache.get(1, 0, []() -> EncodedMeshCache::Entry { throw std::runtime_error("unreadable"); }),
      std::runtime_error);
  EXPECT_EQ(cache.size(), 0u);
  Maker m;
  cache.get(1, 0, [&] { return m(0, 10); });
  EXPECT_EQ(m.calls, 1);
}

}  // namespace
}  // namespace partsynth::server_test

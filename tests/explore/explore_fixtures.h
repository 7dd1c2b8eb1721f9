#pragma once
// Analyzed sample collections shared by the explore and synth tests (generated in-process and
// analyzed without a database: build_shape_graph + edge_features + fit_relations).
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "partsynth/explore/collection_context.h"
#include "partsynth/param/analyze_collection.h"
#include "partsynth/sample/generate.h"

namespace partsynth::testing {

/// The analyzed sample collection of `family` with `count` shapes (seed 1), built once per process.
inline std::shared_ptr<const CollectionContext> sample_context(sample::Family family, int count,
                                                               uint64_t seed = 1) {
  static std::mutex mutex;
  static std::map<std::tuple<int, int, uint64_t>, std::shared_ptr<const CollectionContext>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto key = std::make_tuple(static_cast<int>(family), count, seed);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  sample::SampleOptions o;
  o.count = count;
  o.seed = seed;
  Collection c = sample::generate_collection(family, o);
  CollectionAnalysis a = analyze_collection(c);
  auto ctx = std::make_shared<const CollectionContext>(
      make_collection_context(std::move(c), std::move(a)));
  cache[key] = ctx;
  return ctx;
}

/// Number of parts of collection shape `shape` with label `label`.
inline int parts_with_label(const CollectionContext& ctx, int shape, const std::string& label) {
  const int l = ctx.label_index(label);
  int n = 0;
  for (const auto& p : ctx.analysis.graphs[static_cast<size_t>(shape)].parts) n += p.label == l;
  return n;
}

}  // namespace partsynth::testing

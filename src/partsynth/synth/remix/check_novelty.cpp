// Tested by tests/synth/remix_glb_test.cpp (the novelty value against the nearest collection
// shape).
#include "partsynth/synth/remix/check_novelty.h"

#include <limits>
#include <set>

namespace partsynth {
namespace {

/// The smallest shape_distance from `x` to one of `others`, and its index (−1 when none). The
/// `likely` ones (indices) go first: a small bound early lets the others stop early (exact anyway).
std::pair<double, int> nearest(const SampledShape& x, const std::vector<SampledShape>& others,
                               const std::vector<int>& likely = {}) {
  double best = std::numeric_limits<double>::infinity();
  int at = -1;
  auto visit = [&](size_t i) {
    const double d = shape_distance(x, others[i], best);
    if (d < best || (d == best && static_cast<int>(i) < at)) best = d, at = static_cast<int>(i);
  };
  for (int i : likely)
    if (i >= 0 && static_cast<size_t>(i) < others.size()) visit(static_cast<size_t>(i));
  for (size_t i = 0; i < others.size(); ++i) visit(i);
  return {best, at};
}

}  // namespace

CheckResult check_sources(const SessionShape& shape, const CollectionContext& ctx,
                          int min_sources) {
  CheckResult c = start_check("sources", min_sources, false);
  std::set<int> sources;
  for (int p = 0; p < shape.num_parts(); ++p)
    if (!shape.graph.parts[static_cast<size_t>(p)].faces.empty() &&
        shape.part_origin[static_cast<size_t>(p)].shape >= 0)
      sources.insert(shape.part_origin[static_cast<size_t>(p)].shape);
  c.value = static_cast<double>(sources.size());
  for (int s : sources) c.detail.push_back(ctx.shapes[static_cast<size_t>(s)].name);
  decide(c);
  return c;
}

namespace {

/// A ">= min_distance" check on the nearest of `others` (named by name_of(index)).
template <class NameOf>
CheckResult nearest_check(const char* name, const SampledShape& candidate,
                          const std::vector<SampledShape>& others, double min_distance,
                          const NameOf& name_of, const std::vector<int>& likely = {}) {
  CheckResult c = start_check(name, min_distance, false);
  const auto [d, at] = nearest(candidate, others, likely);
  c.value = d;
  c.detail = {{"nearest", at >= 0 ? nlohmann::json(name_of(static_cast<size_t>(at))) : nullptr}};
  decide(c);
  return c;
}

}  // namespace

CheckResult check_novelty(const SampledShape& candidate,
                          const std::vector<SampledShape>& collection, const CollectionContext& ctx,
                          double min_distance, const std::vector<int>& likely) {
  return nearest_check(
      "novelty", candidate, collection, min_distance, [&](size_t i) { return ctx.shapes[i].name; },
      likely);
}

CheckResult check_diversity(const SampledShape& candidate, const std::vector<SampledShape>& kept,
                            const std::vector<std::string>& kept_names, double min_distance) {
  return nearest_check("diversity", candidate, kept, min_distance,
                       [&](size_t i) { return kept_names[i]; });
}

}  // namespace partsynth

#pragma once
/// Plausibility checks "novel" and "diverse": a remixed shape combines several collection shapes,
/// is not a near copy of any of them, and is not a near copy of another kept shape.
#include <string>
#include <vector>

#include "partsynth/explore/collection_context.h"
#include "partsynth/explore/session_shape.h"
#include "partsynth/synth/remix/check_result.h"
#include "partsynth/synth/remix/shape_distance.h"

namespace partsynth {

/// "sources": value = the number of distinct collection shapes the parts' geometry comes from
/// (PartOrigin::shape of parts with faces); passes when >= min_sources. detail: the names.
CheckResult check_sources(const SessionShape& shape, const CollectionContext& ctx, int min_sources);

/// "novelty": value = the smallest shape_distance from `candidate` to a collection shape;
/// passes when >= min_distance. detail: {"nearest": name}. `collection` is indexed like ctx.shapes;
/// the `likely` nearest (e.g. the candidate's source shapes) are compared first, which only makes
/// the search faster (ties go to the lowest index).
CheckResult check_novelty(const SampledShape& candidate,
                          const std::vector<SampledShape>& collection, const CollectionContext& ctx,
                          double min_distance, const std::vector<int>& likely = {});

/// "diversity": value = the smallest shape_distance from `candidate` to the shapes kept so far
/// (+inf before the first); passes when >= min_distance. detail: {"nearest": kept name}.
CheckResult check_diversity(const SampledShape& candidate, const std::vector<SampledShape>& kept,
                            const std::vector<std::string>& kept_names, double min_distance);

}  // namespace partsynth

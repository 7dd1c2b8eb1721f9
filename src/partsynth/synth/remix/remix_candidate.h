#pragma once
/// Building one remix candidate (thesis §4.4–4.5 as a user would do it, automated): start from a
/// collection shape, then for one or more relations pick the adjacent pair, move its sliders to a
/// target drawn from the collection's density, look up the best fits (eq. 4.10–4.13) and exchange
/// the moving part for a best fit's, aligned on the contacts. Every action is a synthesis-script
/// step (docs/SCRIPT.md) run through the same ScriptRunner as `partsynth synth --script`, so the
/// recorded steps replay to the same shape.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "partsynth/explore/collection_context.h"
#include "partsynth/explore/session_shape.h"

namespace partsynth {

/// A relation a remix may change: the label of the part that is exchanged (moves) and the label
/// of the part it stays attached to.
struct RemixRelation {
  int moving_label = -1;
  int staying_label = -1;
};

/// How candidates are built.
struct CandidatePlan {
  std::vector<int> from;  ///< shapes to start from (empty: any collection shape)
  /// Relations to change (empty: every explorable relation, the part with fewer adjacency edges
  /// moving — a chair's legs and back rather than its seat).
  std::vector<RemixRelation> relations;
  int max_relations = 2;       ///< each candidate changes 1..max_relations distinct relations
  int k = 5;                   ///< best fits looked up per change; the donor is one of them
  double omega = 0.2;          ///< ω of eq. 4.12
  int bins = 20;               ///< histogram bins of the density the targets are drawn from
  std::string scale = "auto";  ///< the exchange's scale rule (docs/SCRIPT.md)
};

/// One built candidate.
struct Candidate {
  int index = -1;  ///< its number in the remix (the random stream's id)
  nlohmann::json steps = nlohmann::json::array();  ///< the script steps, as run
  std::optional<SessionShape> shape;               ///< the result (none when a step failed)
  std::string failure;                             ///< why building stopped (a step's error)
  std::vector<std::string> relations;  ///< the relations changed, in order ("back-seat")
  std::vector<std::string> notices;    ///< the steps' notices
};

/// Build candidate `index` of a remix with `seed`: all its random choices come from its own
/// stream (sample::shape_rng(seed, …, index)), so it does not depend on other candidates.
/// Never throws for a step that cannot be applied: the candidate then has no shape and a failure.
Candidate build_candidate(const std::shared_ptr<const CollectionContext>& ctx,
                          const CandidatePlan& plan, std::uint64_t seed, int index);

}  // namespace partsynth

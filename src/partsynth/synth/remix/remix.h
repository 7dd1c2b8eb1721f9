#pragma once
/// Remix: many new shapes from a collection in one call (thesis §4.4–4.5 automated), each kept only
/// when it passes every plausibility check. docs/REMIX.md describes the checks and how to tune
/// them.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "partsynth/explore/collection_context.h"
#include "partsynth/synth/remix/check_result.h"
#include "partsynth/synth/remix/remix_candidate.h"

namespace partsynth {

/// Whether the standing check applies.
enum class StandingRule {
  automatic,  ///< when at least 90 % of the collection's own shapes pass it (families that stand)
  on,
  off,
};

/// The thresholds of the checks (all lengths relative to the shape's bounding-box diagonal).
struct RemixThresholds {
  double contact_gap = 0.01;  ///< "contacts": largest gap of an adjacent pair, at most
  double penetration = 0.0;  ///< "interpenetration": crossing length of non-adjacent parts, at most
  double stand_margin = 0.0;  ///< "standing": centre of mass inside the ground hull by at least
  double ground_tolerance = 0.005;  ///< vertices this close to the lowest one touch the ground
  StandingRule standing = StandingRule::automatic;
  double mahalanobis = 3.0;  ///< "relations": largest Mahalanobis distance of an edge, at most
  int symmetry_lost = 0;     ///< "symmetry": symmetric pairs no longer symmetric, at most
  int min_sources = 2;       ///< "sources": distinct source shapes, at least
  double novelty = 0.01;     ///< "novelty": shape distance to every collection shape, at least
  double diversity = 0.01;   ///< "diversity": shape distance to every kept shape, at least
};

struct RemixOptions {
  int count = 10;  ///< shapes to keep
  std::uint64_t seed = 1;
  int max_candidates = 0;  ///< candidates to try at most (0: 50 × count)
  int samples = 256;       ///< surface samples per shape for the shape distance
  int batch = 16;          ///< candidates built and checked in parallel at a time
  CandidatePlan plan;
  RemixThresholds thresholds;
};

/// The checks in report order.
const std::vector<std::string>& remix_check_names();

/// A kept shape.
struct RemixShape {
  std::string name;  ///< "remix_0001", …
  Candidate candidate;
  std::vector<CheckResult> checks;  ///< in remix_check_names() order
};

/// What happened over all candidates considered.
struct RemixStats {
  int candidates = 0;       ///< considered, in order, until enough were kept
  int built = 0;            ///< of which every step succeeded
  std::vector<int> passed;  ///< per check (remix_check_names order): built candidates passing it
  int kept = 0;
  bool standing_applies = true;
  double collection_standing = 0.0;   ///< share of the collection's shapes that stand
  std::vector<std::string> failures;  ///< the first few build failures, for the report
};

struct RemixResult {
  std::vector<RemixShape> kept;
  RemixStats stats;
};

/// Called after each batch with (kept so far, candidates considered); may throw to stop.
using RemixProgress = std::function<void(int kept, int considered)>;

/// Build candidates 0, 1, 2, … (in parallel batches, decided in order) and keep those that pass
/// every check until options.count are kept or options.max_candidates were tried. Every check is
/// evaluated for every built candidate (the stats give each check's share). Deterministic per seed:
/// the same options give the same shapes whatever the number of threads.
/// @throws UsageError for invalid options (count < 1, unknown from-shapes …).
RemixResult run_remix(const std::shared_ptr<const CollectionContext>& ctx,
                      const RemixOptions& options, const RemixProgress& progress = {});

}  // namespace partsynth

// Tested by tests/synth/remix_glb_test.cpp (whole remix runs).
#include "partsynth/synth/remix/remix.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>

#include "partsynth/core/error.h"
#include "partsynth/graph/graph_options.h"
#include "partsynth/synth/remix/check_contacts.h"
#include "partsynth/synth/remix/check_interpenetration.h"
#include "partsynth/synth/remix/check_novelty.h"
#include "partsynth/synth/remix/check_relations.h"
#include "partsynth/synth/remix/check_standing.h"
#include "partsynth/synth/remix/check_symmetry.h"
#include "partsynth/synth/remix/part_layout.h"
#include "partsynth/synth/remix/shape_distance.h"

namespace partsynth {
namespace {

/// A candidate with every check but diversity evaluated, and its samples for the diversity check.
struct Evaluated {
  Candidate candidate;
  std::vector<CheckResult> checks;
  SampledShape samples;
};

Evaluated evaluate(const std::shared_ptr<const CollectionContext>& ctx, const RemixOptions& o,
                   const std::vector<SampledShape>& collection, bool standing_applies, int index) {
  Evaluated ev;
  ev.candidate = build_candidate(ctx, o.plan, o.seed, index);
  if (!ev.candidate.shape) return ev;
  const SessionShape& shape = *ev.candidate.shape;
  const RemixThresholds& t = o.thresholds;
  const PartLayout layout = part_layout(shape);
  GraphOptions graph;
  graph.up = ctx->features.up;
  ev.checks.push_back(check_contacts(layout, t.contact_gap));
  ev.checks.push_back(check_interpenetration(layout, t.penetration));
  ev.checks.push_back(check_standing(layout.mesh, ctx->features.up, t.ground_tolerance,
                                     t.stand_margin, standing_applies));
  ev.checks.push_back(check_relations(shape, *ctx, t.mahalanobis));
  ev.checks.push_back(check_symmetry(layout, graph, t.symmetry_lost));
  ev.checks.push_back(check_sources(shape, *ctx, t.min_sources));
  ev.samples = sample_shape(layout.mesh, o.samples);
  std::vector<int> sources;
  for (const PartOrigin& po : shape.part_origin) sources.push_back(po.shape);
  ev.checks.push_back(check_novelty(ev.samples, collection, *ctx, t.novelty, sources));
  return ev;
}

}  // namespace

const std::vector<std::string>& remix_check_names() {
  static const std::vector<std::string> names{"contacts",  "interpenetration", "standing",
                                              "relations", "symmetry",         "sources",
                                              "novelty",   "diversity"};
  return names;
}

RemixResult run_remix(const std::shared_ptr<const CollectionContext>& ctx, const RemixOptions& o,
                      const RemixProgress& progress) {
  if (o.count < 1) throw UsageError("remix: --count must be >= 1");
  if (o.samples < 16) throw UsageError("remix: at least 16 samples per shape");
  for (int s : o.plan.from)
    if (s < 0 || s >= ctx->num_shapes()) throw UsageError("remix: base shape out of range");
  const int max_candidates = o.max_candidates > 0 ? o.max_candidates : 50 * o.count;
  const int batch = std::max(1, o.batch);

  RemixResult out;
  RemixStats& st = out.stats;
  st.passed.assign(remix_check_names().size(), 0);

  // The collection's own shapes: samples for novelty, and whether the family stands.
  std::vector<SampledShape> collection(static_cast<size_t>(ctx->num_shapes()));
  std::vector<char> stands(collection.size(), 0);
  tbb::parallel_for(0, ctx->num_shapes(), [&](int i) {
    const Mesh& m = ctx->shapes[static_cast<size_t>(i)].mesh;
    collection[static_cast<size_t>(i)] = sample_shape(m, o.samples);
    stands[static_cast<size_t>(i)] =
        standing(m, ctx->features.up, o.thresholds.ground_tolerance).margin >=
        o.thresholds.stand_margin;
  });
  st.collection_standing =
      ctx->num_shapes() > 0
          ? static_cast<double>(std::count(stands.begin(), stands.end(), 1)) / ctx->num_shapes()
          : 0.0;
  st.standing_applies =
      o.thresholds.standing == StandingRule::on ||
      (o.thresholds.standing == StandingRule::automatic && st.collection_standing >= 0.9);

  std::vector<SampledShape> kept_samples;
  std::vector<std::string> kept_names;
  for (int first = 0; first < max_candidates && st.kept < o.count; first += batch) {
    const int n = std::min(batch, max_candidates - first);
    std::vector<Evaluated> evs(static_cast<size_t>(n));
    tbb::parallel_for(0, n, [&](int i) {
      evs[static_cast<size_t>(i)] = evaluate(ctx, o, collection, st.standing_applies, first + i);
    });
    for (Evaluated& ev : evs) {
      if (st.kept >= o.count) break;
      ++st.candidates;
      if (!ev.candidate.shape) {
        if (st.failures.size() < 10)
          st.failures.push_back("candidate " + std::to_string(ev.candidate.index) + ": " +
                                ev.candidate.failure);
        continue;
      }
      ++st.built;
      ev.checks.push_back(
          check_diversity(ev.samples, kept_samples, kept_names, o.thresholds.diversity));
      bool all = true;
      for (size_t c = 0; c < ev.checks.size(); ++c) {
        st.passed[c] += ev.checks[c].pass ? 1 : 0;
        all = all && ev.checks[c].pass;
      }
      if (!all) continue;
      char name[32];
      std::snprintf(name, sizeof name, "remix_%04d", st.kept + 1);
      kept_samples.push_back(ev.samples);
      kept_names.push_back(name);
      out.kept.push_back({name, std::move(ev.candidate), std::move(ev.checks)});
      ++st.kept;
    }
    if (progress) progress(st.kept, st.candidates);
  }
  return out;
}

}  // namespace partsynth

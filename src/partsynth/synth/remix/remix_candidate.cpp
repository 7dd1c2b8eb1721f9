// Tested by tests/synth/remix_glb_test.cpp (candidates built in whole remix runs).
#include "partsynth/synth/remix/remix_candidate.h"

#include <algorithm>

#include "partsynth/core/error.h"
#include "partsynth/sample/rng.h"
#include "partsynth/synth/exchange_part.h"
#include "partsynth/synth/remix/target_sampling.h"
#include "partsynth/synth/synth_script.h"

namespace partsynth {
namespace {

using json = nlohmann::json;

constexpr std::uint64_t k_remix_stream = 0x52454D4958ull;  // "REMIX"

/// An adjacent pair the candidate may change next: parts (moving, staying) and its relation.
struct Choice {
  int moving = -1, staying = -1, relation = -1;
};

std::vector<Choice> choices(const SessionShape& shape, const CollectionContext& ctx,
                            const CandidatePlan& plan, const std::vector<int>& used) {
  const ShapeGraph& g = shape.graph;
  std::vector<int> degree(static_cast<size_t>(shape.num_parts()), 0);
  for (const AdjacencyEdge& e : g.adjacency)
    ++degree[static_cast<size_t>(e.p)], ++degree[static_cast<size_t>(e.q)];
  std::vector<Choice> out;
  for (int e = 0; e < shape.num_edges(); ++e) {
    const int r = shape.edge_relation[static_cast<size_t>(e)];
    if (r < 0 || ctx.analysis.relations[static_cast<size_t>(r)].num_params < 1) continue;
    if (std::find(used.begin(), used.end(), r) != used.end()) continue;
    if (std::any_of(out.begin(), out.end(), [&](const Choice& c) { return c.relation == r; }))
      continue;  // one choice per relation: its lowest edge
    const AdjacencyEdge& a = g.adjacency[static_cast<size_t>(e)];
    const int lp = g.parts[static_cast<size_t>(a.p)].label,
              lq = g.parts[static_cast<size_t>(a.q)].label;
    Choice c;
    c.relation = r;
    if (!plan.relations.empty()) {
      for (const RemixRelation& want : plan.relations) {
        if (want.moving_label == lp && want.staying_label == lq) c.moving = a.p, c.staying = a.q;
        if (want.moving_label == lq && want.staying_label == lp) c.moving = a.q, c.staying = a.p;
      }
      if (c.moving < 0) continue;
    } else {
      const bool q_moves = degree[static_cast<size_t>(a.q)] < degree[static_cast<size_t>(a.p)];
      c.moving = q_moves ? a.q : a.p;
      c.staying = q_moves ? a.p : a.q;
    }
    out.push_back(c);
  }
  return out;
}

/// True when `g` has an adjacency edge between a part labeled a and a part labeled b.
bool has_edge_between(const ShapeGraph& g, int a, int b) {
  for (const AdjacencyEdge& e : g.adjacency) {
    const int la = g.parts[static_cast<size_t>(e.p)].label,
              lb = g.parts[static_cast<size_t>(e.q)].label;
    if ((la == a && lb == b) || (la == b && lb == a)) return true;
  }
  return false;
}

}  // namespace

Candidate build_candidate(const std::shared_ptr<const CollectionContext>& ctx,
                          const CandidatePlan& plan, std::uint64_t seed, int index) {
  Candidate cand;
  cand.index = index;
  sample::Rng rng = sample::shape_rng(seed, k_remix_stream, static_cast<std::uint64_t>(index));
  Session session(ctx);
  const std::string file = "remix candidate " + std::to_string(index);
  ScriptRunner runner(session, file);
  auto run = [&](json step) {
    const ScriptStep parsed = parse_step(step, static_cast<int>(cand.steps.size()), file);
    cand.steps.push_back(std::move(step));
    const StepReport rep = runner.run_step(parsed);
    cand.notices.insert(cand.notices.end(), rep.notices.begin(), rep.notices.end());
  };
  try {
    const int n = ctx->num_shapes();
    if (n < 2) throw UsageError("a remix needs at least two shapes");
    const int base = plan.from.empty() ? rng.integer(0, n - 1)
                                       : plan.from[static_cast<size_t>(rng.integer(
                                             0, static_cast<int>(plan.from.size()) - 1))];
    run({{"op", "select_shape"}, {"shape", ctx->shapes[static_cast<size_t>(base)].name}});
    const int changes = rng.integer(1, std::max(1, plan.max_relations));
    std::vector<int> used;
    for (int j = 0; j < changes; ++j) {
      const std::vector<Choice> options = choices(session.shape(), *ctx, plan, used);
      if (options.empty()) {
        if (j == 0) throw UsageError("the shape has no relation to change");
        break;
      }
      const Choice c =
          options[static_cast<size_t>(rng.integer(0, static_cast<int>(options.size()) - 1))];
      used.push_back(c.relation);
      cand.relations.push_back(ctx->relation_name(c.relation));
      run({{"op", "select_edge"}, {"edge", {c.moving, c.staying}}});
      const Eigen::VectorXd y =
          draw_target(ctx->analysis.relations[static_cast<size_t>(c.relation)], rng, plan.bins);
      run({{"op", "set_parameters"},
           {"values", std::vector<double>(y.data(), y.data() + y.size())}});
      run({{"op", "best_fit"},
           {"all_relations", true},
           {"omega", plan.omega},
           {"k", plan.k},
           {"exclude_self", true}});
      // Donors among the best fits that have the moving part's label next to the staying one's.
      const int lm = session.shape().graph.parts[static_cast<size_t>(c.moving)].label;
      const int ls = session.shape().graph.parts[static_cast<size_t>(c.staying)].label;
      std::vector<int> donors;
      for (const ShapeFit& f : runner.last_fits())
        if (has_edge_between(ctx->analysis.graphs[static_cast<size_t>(f.shape)], lm, ls))
          donors.push_back(f.shape);
      if (donors.empty())
        throw UsageError("no best fit has a part labeled " +
                         ctx->labels.names[static_cast<size_t>(lm)] + " next to one labeled " +
                         ctx->labels.names[static_cast<size_t>(ls)]);
      const int donor =
          donors[static_cast<size_t>(rng.integer(0, static_cast<int>(donors.size()) - 1))];
      run({{"op", "exchange"},
           {"shape", ctx->shapes[static_cast<size_t>(donor)].name},
           {"scale", plan.scale}});
    }
    cand.shape = session.shape();
  } catch (const Error& e) {
    cand.failure = e.what();
    cand.shape.reset();
  }
  return cand;
}

}  // namespace partsynth

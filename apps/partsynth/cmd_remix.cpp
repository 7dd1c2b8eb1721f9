// Tested by tests/synth/remix_glb_test.cpp (runs `partsynth remix` and its option errors).

// `partsynth remix DB --count N -o DIR`: many new shapes from an analyzed collection, each kept
// only when it passes every plausibility check (docs/REMIX.md; thesis §4.4–4.5 automated).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/session_context.h"
#include "partsynth/synth/remix/remix.h"
#include "partsynth/synth/remix/remix_report.h"

namespace partsynth::cli {
namespace {

struct RemixSettings {
  std::filesystem::path db, out;
  std::vector<std::string> from, relations;
  std::string standing = "auto", up = "y";
  bool html = false, force = false, json = false, quiet = false;
  RemixOptions options;
};

RemixRelation parse_relation(const std::string& text, const CollectionContext& ctx) {
  const auto c = text.find(':');
  if (c == std::string::npos || c == 0 || c + 1 == text.size())
    throw UsageError("--relations: '" + text +
                     "' is not MOVING:STAYING (label names, e.g. legs:seat)");
  RemixRelation r{ctx.label_index(text.substr(0, c)), ctx.label_index(text.substr(c + 1))};
  if (ctx.analysis.find_relation(r.moving_label, r.staying_label) < 0)
    throw UsageError("--relations: labels " + text + " are never adjacent in the collection");
  return r;
}

int run_remix_command(RemixSettings s) {
  const auto t0 = std::chrono::steady_clock::now();
  RemixOptions& o = s.options;
  if (s.standing == "auto")
    o.thresholds.standing = StandingRule::automatic;
  else if (s.standing == "on")
    o.thresholds.standing = StandingRule::on;
  else if (s.standing == "off")
    o.thresholds.standing = StandingRule::off;
  else
    throw UsageError("--standing must be auto, on or off (got '" + s.standing + "')");
  const auto ctx = open_session_context(s.db, s.up);
  for (const std::string& name : s.from) o.plan.from.push_back(ctx->shape_index(name));
  for (const std::string& r : s.relations) o.plan.relations.push_back(parse_relation(r, *ctx));
  const RemixResult result = run_remix(ctx, o, [&](int kept, int considered) {
    if (!s.quiet && !s.json)
      std::fprintf(stderr, "\rremix: %d of %d kept, %d candidates", kept, o.count, considered);
  });
  if (!s.quiet && !s.json) std::fprintf(stderr, "\n");
  write_remix_folder(s.out, result, *ctx, o, s.db.string(), s.html, s.force);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const RemixStats& st = result.stats;
  if (s.json) {
    nlohmann::json j = remix_to_json(result, *ctx, o, s.db.string())["stats"];
    j["seconds"] = seconds;
    j["output"] = s.out.string();
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("kept %d of %d candidates (%d built) in %.1f s\n", st.kept, st.candidates, st.built,
                seconds);
    std::printf("share of built candidates passing each check:");
    for (size_t c = 0; c < remix_check_names().size(); ++c)
      std::printf(" %s %.0f%%", remix_check_names()[c].c_str(),
                  st.built > 0 ? 100.0 * st.passed[c] / st.built : 0.0);
    std::printf("\nstanding %s (%.0f%% of the collection stands)\n",
                st.standing_applies ? "checked" : "not checked", 100 * st.collection_standing);
    std::printf("wrote %s\n", s.out.string().c_str());
  }
  if (st.kept < o.count) {
    std::fprintf(stderr, "notice: only %d of %d shapes passed every check within %d candidates\n",
                 st.kept, o.count, st.candidates);
  }
  return k_ok;
}

}  // namespace

void add_remix_command(CLI::App& root, const GlobalOptions& global, Action& action) {
  auto s = std::make_shared<RemixSettings>();
  RemixOptions& o = s->options;
  RemixThresholds& t = o.thresholds;
  CLI::App* cmd = root.add_subcommand(
      "remix",
      "Many new shapes from the collection, each passing every plausibility check "
      "(docs/REMIX.md)");
  cmd->add_option("db", s->db, "Analyzed collection database")->required();
  cmd->add_option("-o,--output", s->out, "New output folder")->required();
  cmd->add_option("--count", o.count, "Shapes to keep")->capture_default_str();
  cmd->add_option("--seed", o.seed, "Random seed (same seed, same shapes)")->capture_default_str();
  cmd->add_option("--from", s->from, "Start only from these shapes (names)");
  cmd->add_option("--relations", s->relations,
                  "Change only these relations, MOVING:STAYING label names (legs:seat)");
  cmd->add_option("--max-relations", o.plan.max_relations, "Relations changed per shape, at most")
      ->capture_default_str();
  cmd->add_option("--max-candidates", o.max_candidates, "Candidates tried at most (0: 50 x count)")
      ->capture_default_str();
  cmd->add_option("--k", o.plan.k, "Best fits per change; the donor is one of them")
      ->capture_default_str();
  cmd->add_option("--omega", o.plan.omega, "Part-count weight of the best fit (eq. 4.12)")
      ->capture_default_str();
  cmd->add_option("--scale", o.plan.scale, "Exchange scale: auto, anchor, contact or none")
      ->capture_default_str();
  cmd->add_option("--samples", o.samples, "Surface samples per shape for the shape distance")
      ->capture_default_str();
  cmd->add_option("--max-gap", t.contact_gap,
                  "contacts: largest gap of adjacent parts (of the diagonal)")
      ->capture_default_str();
  cmd->add_option("--max-penetration", t.penetration,
                  "interpenetration: crossing length of non-adjacent parts (of the diagonal)")
      ->capture_default_str();
  cmd->add_option("--standing", s->standing,
                  "standing check: auto (when the collection stands), on, off")
      ->capture_default_str();
  cmd->add_option("--stand-margin", t.stand_margin,
                  "standing: centre of mass inside the ground hull by at least (of the diagonal)")
      ->capture_default_str();
  cmd->add_option("--ground-tolerance", t.ground_tolerance,
                  "standing: height above the lowest vertex that still touches the ground")
      ->capture_default_str();
  cmd->add_option("--max-mahalanobis", t.mahalanobis,
                  "relations: largest Mahalanobis distance of an edge's features")
      ->capture_default_str();
  cmd->add_option("--max-symmetry-lost", t.symmetry_lost, "symmetry: symmetric pairs lost, at most")
      ->capture_default_str();
  cmd->add_option("--min-sources", t.min_sources, "sources: distinct source shapes, at least")
      ->capture_default_str();
  cmd->add_option("--min-novelty", t.novelty, "novelty: shape distance to every collection shape")
      ->capture_default_str();
  cmd->add_option("--min-diversity", t.diversity, "diversity: shape distance to every kept shape")
      ->capture_default_str();
  cmd->add_option("--up", s->up, "Up axis the database was analyzed with (as analyze --up)")
      ->capture_default_str();
  cmd->add_flag("--html", s->html, "Also write thumbs/*.png and the contact sheet index.html");
  cmd->add_flag("--force", s->force, "Replace the output folder if it exists");
  cmd->add_flag("--json", s->json, "Print the statistics as JSON");
  cmd->callback([s, &global, &action] {
    s->quiet = global.quiet;
    action = [s] { return run_remix_command(*s); };
  });
}

}  // namespace partsynth::cli

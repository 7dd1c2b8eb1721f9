// Tested by tests/cli/analyze_relations_test.cpp (runs `partsynth analyze` as a user would).

// `partsynth analyze DB`: the parameterization stage (thesis §4.3) over a collection database.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/up_axis.h"

namespace partsynth::cli {
namespace {

struct AnalyzeSettings {
  std::filesystem::path db;
  AnalysisOptions options;
  std::string up = "y";
  bool raw = false;
  bool json = false;
  bool verbose = false;
};

int run_analyze(AnalyzeSettings s) {
  s.options.features.up = parse_up_axis(s.up);
  s.options.relations.standardized = !s.raw;
  if (s.options.graph.gap_fraction < 0 || s.options.graph.gap_fraction > 0.5)
    throw UsageError("--gap must be in [0, 0.5]");
  if (s.options.relations.min_variance < 0) throw UsageError("--min-variance must be >= 0");
  Database db = Database::open(s.db);
  AnalyzeReport report;
  {
    Progress progress("analyze", static_cast<long>(db.list_shapes().size()));
    report = analyze_database(db, s.options, &progress);
  }
  const CollectionAnalysis a = load_analysis(db);
  const LabelSet labels = db.labels();
  long edges = 0, parts = 0;
  for (const auto& g : a.graphs)
    edges += static_cast<long>(g.adjacency.size()), parts += static_cast<long>(g.parts.size());
  if (s.json) {
    nlohmann::json rel = nlohmann::json::array();
    for (const Relation& r : a.relations)
      rel.push_back({{"name", labels.names[r.label_a] + "-" + labels.names[r.label_b]},
                     {"edges", r.edges.size()},
                     {"mode", parameter_mode_name(r.mode)}});
    nlohmann::json j = {{"database", s.db.string()}, {"computed", report.computed},
                        {"reused", report.reused},   {"parts", parts},
                        {"adjacency_edges", edges},  {"relations", rel},
                        {"notes", report.notes}};
    std::printf("%s\n", j.dump(2).c_str());
    return k_ok;
  }
  std::printf(
      "%s: %zu shapes analyzed (%d computed, %d unchanged): %ld parts, %ld adjacency edges, "
      "%zu relations\n",
      s.db.string().c_str(), a.graphs.size(), report.computed, report.reused, parts, edges,
      a.relations.size());
  const size_t shown = s.verbose ? report.notes.size() : std::min<size_t>(report.notes.size(), 8);
  for (size_t i = 0; i < shown; ++i) std::fprintf(stderr, "note: %s\n", report.notes[i].c_str());
  if (shown < report.notes.size())
    std::fprintf(stderr, "note: … %zu more (use --verbose)\n", report.notes.size() - shown);
  return k_ok;
}

}  // namespace

void add_analyze_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<AnalyzeSettings>();
  CLI::App* cmd = root.add_subcommand(
      "analyze",
      "Parameterization (thesis §4.3): part graphs, contacts, symmetries, spatial "
      "features and relation PCA");
  cmd->add_option("db", s->db, "Collection database")->required();
  cmd->add_option("--up", s->up, "Up axis of the shapes: x, y, z, -x, -y, -z")
      ->capture_default_str();
  cmd->add_option("--gap", s->options.graph.gap_fraction,
                  "Parts closer than this fraction of the shape diagonal are adjacent")
      ->capture_default_str();
  cmd->add_option("--min-variance", s->options.relations.min_variance,
                  "Features with a smaller variance are dropped (thesis: 0.005)")
      ->capture_default_str();
  cmd->add_flag("--raw", s->raw,
                "PCA on the raw covariance instead of standardized features (THESIS-NOTES 1)");
  cmd->add_flag(
      "--no-symmetry", [s](int64_t) { s->options.graph.detect_symmetry = false; },
      "Skip symmetry detection");
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->add_flag("-v,--verbose", s->verbose, "Print every note");
  cmd->callback([s, &action] { action = [s] { return run_analyze(*s); }; });
}

}  // namespace partsynth::cli

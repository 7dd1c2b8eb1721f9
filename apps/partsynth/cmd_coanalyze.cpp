// Tested by tests/coanalysis/clustering/coanalyze_cli_test.cpp (runs `partsynth coanalyze` as a
// user would).

// `partsynth coanalyze DB`: the co-analysis stage (thesis §4.2): features, segmentation,
// clustering, optional refinement; writes consistent per-face labels into the database.
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/parse_number.h"
#include "partsynth/preparation_output.h"
#include "partsynth/store/database.h"
#include "partsynth/up_axis.h"
#include "partsynth/weights_option.h"

namespace partsynth::cli {
namespace {

struct CoanalyzeSettings {
  std::filesystem::path db;
  CoanalysisOptions options;
  std::string up = "y";
  std::string weights;
  std::string clusters = "3";
  bool json = false;
};

/// `--clusters N` or `--clusters auto` (the eigengap estimate).
void parse_clusters_option(const std::string& text, CoanalysisOptions& o) {
  if (text == "auto") {
    o.auto_clusters = true;
    return;
  }
  int k = 0;
  if (!parse_int(text, k) || k < 1)
    throw UsageError("--clusters: expected a count >= 1 or 'auto', got '" + text + "'");
  o.clusters = k;
}

int run_coanalyze(CoanalyzeSettings s) {
  parse_clusters_option(s.clusters, s.options);
  s.options.features.up = parse_up_axis(s.up);
  s.options.features.weights = parse_weights_option(s.weights, coanalysis_feature_weights());
  Database db = Database::open(s.db);
  const CoanalyzeReport r = coanalyze_database(db, s.options);
  const LabelDiagnostics& d = r.diagnostics;
  if (s.json) {
    nlohmann::json per_label = nlohmann::json::array();
    for (const auto& l : d.labels)
      per_label.push_back({{"name", l.name},
                           {"shapes", l.shapes},
                           {"shape_share", l.shape_share},
                           {"area_share", l.area_share}});
    nlohmann::json j = {
        {"database", s.db.string()},
        {"shapes", r.shapes},
        {"labels", r.label_names},
        {"label_statistics", per_label},
        {"single_label_shapes", d.single_label_shapes},
        {"degenerate", d.degenerate()},
        {"warnings", d.warnings},
        {"features_computed", r.features.computed},
        {"features_cached", r.features.cached},
        {"preparation", preparation_json(r.features.shape_names, r.features.preparation)},
        {"seconds",
         {{"features", r.seconds_features},
          {"segmentation", r.seconds_segmentation},
          {"clustering", r.seconds_clustering},
          {"refinement", r.seconds_refinement}}}};
    std::printf("%s\n", j.dump(2).c_str());
    return k_ok;
  }
  std::string names;
  for (const auto& n : r.label_names) names += (names.empty() ? "" : ", ") + n;
  std::printf(
      "%s: %d shapes co-analyzed into %d labels (%s); features %d computed, %d cached; "
      "%.1f s features, %.1f s segmentation, %.1f s clustering, %.1f s refinement\n",
      s.db.string().c_str(), r.shapes, r.num_labels, names.c_str(), r.features.computed,
      r.features.cached, r.seconds_features, r.seconds_segmentation, r.seconds_clustering,
      r.seconds_refinement);
  std::printf("  %s\n", preparation_line(r.features.shape_names, r.features.preparation).c_str());
  for (const auto& l : d.labels)
    std::printf("  %-16s in %5.1f%% of the shapes (%d), %5.1f%% of the area\n", l.name.c_str(),
                100.0 * l.shape_share, l.shapes, 100.0 * l.area_share);
  for (const auto& w : d.warnings)
    std::fprintf(stderr, "warning: degenerate result: %s\n", w.c_str());
  std::fprintf(stderr, "note: labels changed: run `partsynth analyze %s` again\n",
               s.db.string().c_str());
  return k_ok;
}

}  // namespace

void add_coanalyze_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<CoanalyzeSettings>();
  CLI::App* cmd = root.add_subcommand(
      "coanalyze",
      "Co-analysis (thesis §4.2): features, segmentation, segment clustering and "
      "optional refinement; writes consistent labels into the database");
  cmd->add_option("db", s->db, "Collection database")->required();
  std::string seg_names, cl_names;
  for (const auto& n : segmentation_algorithm_names())
    seg_names += (seg_names.empty() ? "" : ", ") + n;
  for (const auto& n : clustering_algorithm_names()) cl_names += (cl_names.empty() ? "" : ", ") + n;
  cmd->add_option("--segment", s->options.segmentation, "Segmentation method: " + seg_names)
      ->capture_default_str();
  cmd->add_option("--segments", s->options.segments, "Segments per shape")->capture_default_str();
  cmd->add_option("--cluster", s->options.clustering, "Clustering method: " + cl_names)
      ->capture_default_str();
  cmd->add_option("--clusters", s->clusters, "Number of labels, or 'auto' (eigengap estimate)")
      ->capture_default_str();
  cmd->add_flag(
      "--refine,!--no-refine", s->options.refine,
      "Refine the labels with a per-label feature model and graph cuts (default on, never "
      "with --cluster passthrough; "
      "--no-refine: the clustering's labels as they are)");
  cmd->add_option("--smoothness", s->options.refinement.smoothness.smoothness,
                  "Refinement: weight of the boundary term")
      ->capture_default_str();
  cmd->add_option("--iterations", s->options.refinement.iterations,
                  "Refinement: model/graph-cut rounds")
      ->capture_default_str();
  cmd->add_option("--weights", s->weights,
                  "Feature weights NAME=VALUE,... (" + feature_name_list() +
                      "; 0 = off); defaults: gc=0, cf=0, every other feature 1");
  cmd->add_option("--up", s->up, "Up axis of the shapes: x, y, z, -x, -y, -z")
      ->capture_default_str();
  cmd->add_flag("--keep-names", s->options.keep_names,
                "Name new labels after the stored labels they overlap most");
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->callback([s, &action] { action = [s] { return run_coanalyze(*s); }; });
}

}  // namespace partsynth::cli

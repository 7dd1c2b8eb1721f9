// Tested by tests/cli/analyze_relations_test.cpp (runs `partsynth relations`: table, --json,
// --svg).

// `partsynth relations DB`: the relations of an analyzed collection in the layout of the
// thesis's Tables B.1–B.3, as JSON, or as SVG plots.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/param/relation_json.h"
#include "partsynth/relation_plot.h"

namespace partsynth::cli {
namespace {

struct RelationsSettings {
  std::filesystem::path db;
  bool json = false;
  bool covariance = false;
  bool edges = false;
  std::filesystem::path plot_dir;
};

std::string relation_name(const Relation& r, const LabelSet& labels) {
  return labels.names.at(r.label_a) + "-" + labels.names.at(r.label_b);
}

void print_table(const Relation& r, const LabelSet& labels, bool covariance) {
  std::printf("\n%s: %zu edges, %d..%d per shape, parameters: %s (%s PCA)\n",
              relation_name(r, labels).c_str(), r.edges.size(), r.edges_per_shape_min,
              r.edges_per_shape_max, parameter_mode_name(r.mode),
              r.standardized ? "standardized" : "raw");
  if (!r.note.empty()) std::printf("  note: %s\n", r.note.c_str());
  // Table B.2: variances; Table B.3: PC variances and coefficients.
  std::printf("  %-8s %10s %6s", "feature", "variance", "kept");
  for (int c = 0; c < r.num_params; ++c) std::printf("   PC%d coeff", c + 1);
  std::printf("\n");
  for (int f = 0; f < k_num_features; ++f) {
    std::printf("  %-8s %10.4f %6s", feature_name(f), r.variance[f], r.kept[f] ? "yes" : "drop");
    for (int c = 0; c < r.num_params; ++c) {
      if (r.kept[f])
        std::printf(" %11.4f", r.coefficients(f, c));
      else
        std::printf(" %11s", "-");
    }
    std::printf("\n");
  }
  if (!r.pc_variances.empty()) {
    std::printf("  PC variances:");
    for (size_t c = 0; c < r.pc_variances.size(); ++c)
      std::printf(" %.4f%s", r.pc_variances[c],
                  static_cast<int>(c) < r.num_params &&
                          (r.mode == ParameterMode::one_pc || r.mode == ParameterMode::two_pcs)
                      ? "*"
                      : "");
    std::printf("   (* = used as parameter)\n");
  }
  if (covariance) {  // Table B.1's form
    std::printf("  covariance  %8s %8s %8s %8s\n", "d_y", "d_xz", "theta", "s");
    for (int i = 0; i < 4; ++i) {
      std::printf("  %-10s", feature_name(i));
      for (int j = 0; j < 4; ++j) std::printf(" %8.4f", r.covariance(i, j));
      std::printf("\n");
    }
  }
}

int run_relations(const RelationsSettings& s) {
  Database db = Database::open(s.db);
  const CollectionAnalysis a = load_relations(db);  // no per-shape graph, no mesh
  const LabelSet labels = db.labels();
  if (!s.plot_dir.empty()) {
    std::filesystem::create_directories(s.plot_dir);
    for (const Relation& r : a.relations) {
      const std::string name = relation_name(r, labels);
      const auto path = s.plot_dir / (name + ".svg");
      const auto tmp = s.plot_dir / (name + ".svg.tmp");
      {
        std::ofstream out(tmp);
        out << relation_plot_svg(r, name);
        if (!out) throw InputError(tmp.string(), "", "cannot write");
      }
      std::filesystem::rename(tmp, path);
      if (!s.json) std::printf("wrote %s\n", path.string().c_str());
    }
  }
  if (s.json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const Relation& r : a.relations) {
      nlohmann::json j = relation_to_json(r, &labels);
      if (!s.edges) j.erase("edges");
      arr.push_back(std::move(j));
    }
    nlohmann::json out = {{"database", s.db.string()},
                          {"shapes", a.shape_names.size()},
                          {"standardized", a.standardized},
                          {"relations", arr}};
    std::printf("%s\n", out.dump(2).c_str());
    return k_ok;
  }
  if (s.plot_dir.empty() || s.covariance) {
    std::printf("%s: %zu shapes, %zu relations\n", s.db.string().c_str(), a.shape_names.size(),
                a.relations.size());
    for (const Relation& r : a.relations) print_table(r, labels, s.covariance);
  }
  return k_ok;
}

}  // namespace

void add_relations_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<RelationsSettings>();
  CLI::App* cmd = root.add_subcommand(
      "relations", "Show the relations of an analyzed collection (Tables B.1-B.3 of the thesis)");
  cmd->add_option("db", s->db, "Collection database (after `partsynth analyze`)")->required();
  cmd->add_flag("--covariance", s->covariance, "Also print each relation's covariance matrix");
  cmd->add_flag("--json", s->json, "Everything as JSON");
  cmd->add_flag("--edges", s->edges, "With --json: include every edge's features and scores");
  cmd->add_option("--plot", s->plot_dir, "Write one SVG per relation into this folder");
  cmd->callback([s, &action] { action = [s] { return run_relations(*s); }; });
}

}  // namespace partsynth::cli

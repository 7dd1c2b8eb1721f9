// Tested by tests/synth/cli_test.cpp (runs `partsynth explore` as a user would).

// `partsynth explore DB --shape NAME --edge P:Q --set a[,b]`: alter the parameters of one
// adjacency edge and list the best-fitting shapes (thesis §4.4).
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/parse_number.h"
#include "partsynth/explore/explore_json.h"
#include "partsynth/explore/session.h"
#include "partsynth/session_context.h"

namespace partsynth::cli {
namespace {

struct ExploreSettings {
  std::filesystem::path db;
  std::string shape;
  std::string edge;
  std::string set;
  bool all_relations = false;
  BestFitOptions fit;
  bool exclude_self = false;
  bool json = false;
  std::string up = "y";  ///< the up axis the database was analyzed with (analyze --up)
};

Eigen::VectorXd parse_values(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double x = 0;
    if (!parse_double(item, x))
      throw UsageError("--set: '" + item + "' is not a number (expected a or a,b)");
    v.push_back(x);
  }
  if (v.empty() || v.size() > 2) throw UsageError("--set expects one or two values: a or a,b");
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::string values(const Eigen::VectorXd& y) {
  std::string s;
  char buf[40];
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.6g", i ? ", " : "", y[i]);
    s += buf;
  }
  return "(" + s + ")";
}

int run_explore(const ExploreSettings& s) {
  const auto colon = s.edge.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == s.edge.size())
    throw UsageError("--edge expects P:Q (part indices or label names), got '" + s.edge + "'");
  const auto ctx = open_session_context(s.db, s.up);
  Session session(ctx);
  session.select_shape(s.shape);
  const EdgeSelection sel = session.select_edge(s.edge.substr(0, colon), s.edge.substr(colon + 1));
  // Copies: later edits push new states (references into the history would dangle).
  const int r = session.shape().edge_relation[static_cast<size_t>(sel.edge)];
  const Eigen::VectorXd y_before = session.shape().parameters[static_cast<size_t>(sel.edge)];
  nlohmann::json edit_json = nullptr;
  ParameterEdit edit;
  if (!s.set.empty()) {
    edit = session.set_parameters(parse_values(s.set));
    edit_json = parameter_edit_to_json(edit);
  }
  BestFitOptions fit = s.fit;
  fit.all_relations = s.all_relations;
  fit.exclude_shape = s.exclude_self ? session.shape().origin_shape : -1;
  std::vector<ShapeFit> shapes;
  std::vector<EdgeFit> edges;
  if (fit.all_relations)
    shapes = session.best_fit_shapes(fit);
  else
    edges = session.best_fit_edges(fit);

  const SessionShape& now = session.shape();
  const int m = moving_part(now.graph, sel), a = anchor_part(now.graph, sel);
  if (s.json) {
    nlohmann::json j = {
        {"database", s.db.string()},
        {"shape", s.shape},
        {"edge",
         {{"index", sel.edge},
          {"moving", m},
          {"anchor", a},
          {"relation", r >= 0 ? nlohmann::json(ctx->relation_name(r)) : nlohmann::json(nullptr)},
          {"parameters",
           std::vector<double>(now.parameters[static_cast<size_t>(sel.edge)].data(),
                               now.parameters[static_cast<size_t>(sel.edge)].data() +
                                   now.parameters[static_cast<size_t>(sel.edge)].size())}}},
        {"edit", edit_json},
        {"all_relations", fit.all_relations},
        {"omega", fit.omega},
        {"k", fit.k},
        {"exclude_self", s.exclude_self}};
    if (fit.all_relations)
      j["best_fits"] = shape_fits_to_json(shapes, *ctx);
    else
      j["best_fits"] = edge_fits_to_json(edges, *ctx);
    std::printf("%s\n", j.dump(2).c_str());
    return k_ok;
  }
  for (const std::string& n : edit.notices) std::fprintf(stderr, "notice: %s\n", n.c_str());
  std::printf("%s: edge %s - %s", s.shape.c_str(), part_description(now, *ctx, m).c_str(),
              part_description(now, *ctx, a).c_str());
  if (r >= 0) std::printf(", relation %s", ctx->relation_name(r).c_str());
  std::printf("\n  parameters %s", values(y_before).c_str());
  if (!s.set.empty()) std::printf(" -> %s", values(edit.parameters).c_str());
  std::printf("\n");
  if (!s.set.empty())
    std::printf("  %zu edge(s) changed, %zu OBB(s) moved\n", edit.edges.size(), edit.moves.size());
  if (fit.all_relations) {
    std::printf("best fits over all relations (omega %g):\n", fit.omega);
    for (size_t i = 0; i < shapes.size(); ++i)
      std::printf("  %2zu. %-24s distance %.6g\n", i + 1,
                  ctx->shapes[static_cast<size_t>(shapes[i].shape)].name.c_str(),
                  shapes[i].distance);
  } else {
    std::printf("best fitting %s edges:\n", r >= 0 ? ctx->relation_name(r).c_str() : "");
    for (size_t i = 0; i < edges.size(); ++i) {
      const AdjacencyEdge& e = ctx->analysis.graphs[static_cast<size_t>(edges[i].shape)]
                                   .adjacency[static_cast<size_t>(edges[i].edge)];
      std::printf("  %2zu. %-24s edge %d (parts %d:%d) distance %.6g\n", i + 1,
                  ctx->shapes[static_cast<size_t>(edges[i].shape)].name.c_str(), edges[i].edge, e.p,
                  e.q, edges[i].distance);
    }
  }
  return k_ok;
}

}  // namespace

void add_explore_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<ExploreSettings>();
  CLI::App* cmd = root.add_subcommand(
      "explore", "Alter the parameters of an adjacency edge and list the best fits (thesis §4.4)");
  cmd->add_option("db", s->db, "Analyzed collection database")->required();
  cmd->add_option("-s,--shape", s->shape, "Start shape")->required();
  cmd->add_option("-e,--edge", s->edge,
                  "Edge P:Q as part indices or unique label names (P moves), e.g. legs:seat")
      ->required();
  cmd->add_option("--set", s->set, "New parameter value(s) a or a,b (clamped to the range)");
  cmd->add_flag("--all-relations", s->all_relations,
                "Best shapes over all relations (eq. 4.11-4.13) instead of best edges (eq. 4.10)");
  cmd->add_option("--omega", s->fit.omega, "Weight of the part-count term (eq. 4.12)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("-k,--k", s->fit.k, "Number of results")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--exclude-self", s->exclude_self, "Leave the start shape out of the results");
  cmd->add_option("--up", s->up, "Up axis the database was analyzed with (as analyze --up)")
      ->capture_default_str();
  cmd->add_flag("--json", s->json, "Print the result as JSON");
  cmd->callback([s, &action] { action = [s] { return run_explore(*s); }; });
}

}  // namespace partsynth::cli

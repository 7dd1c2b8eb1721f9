// Tested by tests/cli/import_info_test.cpp (runs `partsynth info` after each import).

// `partsynth info DB`: what a collection database holds — shapes, faces, labels, parts per label.
// Reads no mesh: faces and shapes per label come from the stored labels, the parts per label
// (after merging intersecting same-label parts, thesis §4.3.1) from the stored analysis, and are
// not reported when there is no current one.
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/progress.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/store/database.h"

namespace partsynth::cli {
namespace {

struct InfoSettings {
  std::filesystem::path db;
  bool json = false;
  bool per_shape = false;
};

struct LabelStats {
  long shapes = 0, faces = 0, parts = 0;
};

int run_info(const InfoSettings& s) {
  Database db = Database::open(s.db);
  const LabelSet labels = db.labels();
  std::vector<LabelStats> stats(labels.size());
  long total_faces = 0, total_vertices = 0, unlabeled_faces = 0;
  nlohmann::json shapes_json = nlohmann::json::array();
  // Parts and adjacencies of the stored analysis, when there is a current one.
  const StoredAnalysis stored = read_analysis(db);
  const std::optional<CollectionAnalysis>& analysis = stored.analysis;
  // Labels and components only (Database::list_shape_labels): no mesh is read. The parts per
  // label are those of the stored analysis — intersecting same-label parts merged (thesis
  // §4.3.1), which needs the geometry; without a current analysis they are not reported (faces
  // and shapes per label come from the stored labels either way).
  const auto shapes = db.list_shape_labels();
  Progress progress("info", static_cast<long>(shapes.size()));
  for (size_t si = 0; si < shapes.size(); ++si) {
    const Database::ShapeLabels& sl = shapes[si];
    const auto& row = sl.row;
    total_faces += row.num_faces;
    total_vertices += row.num_vertices;
    std::vector<long> faces_of(labels.size(), 0), parts_of(labels.size(), 0);
    for (Eigen::Index f = 0; f < sl.labels.size(); ++f) {
      const int l = sl.labels[f];
      if (l < 0 || l >= labels.size())
        ++unlabeled_faces;
      else
        ++faces_of[l];
    }
    Shape components;  // for Shape::num_components
    components.components = sl.components;
    nlohmann::json faces_json = nlohmann::json::object();
    for (int l = 0; l < labels.size(); ++l) {
      if (faces_of[l] == 0) continue;
      stats[l].shapes += 1;
      stats[l].faces += faces_of[l];
      faces_json[labels.names[l]] = faces_of[l];
    }
    shapes_json.push_back({{"name", row.name},
                           {"source", row.source_path},
                           {"faces", row.num_faces},
                           {"vertices", row.num_vertices},
                           {"components", components.num_components()},
                           {"faces_per_label", faces_json}});
    if (analysis) {
      const ShapeGraph& g = analysis->graphs[si];
      nlohmann::json parts_json = nlohmann::json::object();
      for (const PartNode& p : g.parts)
        if (p.label >= 0 && p.label < labels.size()) parts_of[p.label] += 1;
      for (int l = 0; l < labels.size(); ++l) {
        if (parts_of[l] == 0) continue;
        stats[l].parts += parts_of[l];
        parts_json[labels.names[l]] = parts_of[l];
      }
      nlohmann::json adj = nlohmann::json::array();
      for (const AdjacencyEdge& e : g.adjacency)
        adj.push_back(
            {{"p", e.p},
             {"q", e.q},
             {"labels", {labels.names.at(g.parts[e.p].label), labels.names.at(g.parts[e.q].label)}},
             {"kind", adjacency_kind_name(e.kind)}});
      shapes_json.back()["parts"] = static_cast<long>(g.parts.size());
      shapes_json.back()["parts_per_label"] = parts_json;
      shapes_json.back()["graph_parts"] = g.parts.size();
      shapes_json.back()["adjacencies"] = adj;
      shapes_json.back()["symmetries"] = g.symmetry.size();
    }
    progress.tick();
  }
  progress.done();

  nlohmann::json labels_json = nlohmann::json::array();
  for (int l = 0; l < labels.size(); ++l) {
    labels_json.push_back({{"name", labels.names[l]},
                           {"color", labels.colors[l]},
                           {"shapes", stats[l].shapes},
                           {"faces", stats[l].faces}});
    if (analysis) labels_json.back()["parts"] = stats[l].parts;
  }
  if (s.json) {
    nlohmann::json j = {{"database", s.db.string()},
                        {"schema_version", Database::k_schema_version},
                        {"family", db.meta("family").value_or("")},
                        {"shapes", shapes.size()},
                        {"faces", total_faces},
                        {"vertices", total_vertices},
                        {"unlabeled_faces", unlabeled_faces},
                        {"labels", labels_json},
                        {"analyzed", analysis.has_value()},
                        {"analysis", analysis_status_name(stored.status)},
                        {"parts_counted", analysis.has_value()}};
    if (analysis) {
      long edges = 0;
      for (const auto& g : analysis->graphs) edges += static_cast<long>(g.adjacency.size());
      j["adjacency_edges"] = edges;
      j["relations"] = analysis->relations.size();
    }
    if (s.per_shape) j["per_shape"] = shapes_json;
    std::printf("%s\n", j.dump(2).c_str());
    return k_ok;
  }
  std::printf("%s: %zu shapes, %ld faces, %ld vertices", s.db.string().c_str(), shapes.size(),
              total_faces, total_vertices);
  if (auto fam = db.meta("family")) std::printf(", family %s", fam->c_str());
  std::printf("\n\n%-16s %8s %10s %8s %12s\n", "label", "shapes", "faces", "parts", "parts/shape");
  for (int l = 0; l < labels.size(); ++l) {
    std::printf("%-16s %8ld %10ld", labels.names[l].c_str(), stats[l].shapes, stats[l].faces);
    if (analysis)
      std::printf(" %8ld %12.2f\n", stats[l].parts,
                  stats[l].shapes ? double(stats[l].parts) / double(stats[l].shapes) : 0.0);
    else
      std::printf(" %8s %12s\n", "-", "-");
  }
  if (unlabeled_faces) std::printf("(%ld unlabeled faces)\n", unlabeled_faces);
  if (analysis) {
    long edges = 0, sym = 0;
    for (const auto& g : analysis->graphs)
      edges += static_cast<long>(g.adjacency.size()), sym += static_cast<long>(g.symmetry.size());
    std::printf("analyzed: %ld adjacency edges, %ld symmetry edges, %zu relations\n", edges, sym,
                analysis->relations.size());
  } else {
    // The parts are counted after merging intersecting same-label parts, from the geometry:
    // that is `analyze`'s work, which info does not redo.
    std::printf(
        "%s\nparts per label: not counted without a current analysis (faces and shapes "
        "come from the stored labels)\n",
        stored.message.c_str());
  }
  if (s.per_shape) {
    std::printf("\n%-24s %9s %9s %6s %6s %6s %6s\n", "shape", "faces", "vertices", "comps", "parts",
                "adj", "sym");
    for (const auto& j : shapes_json)
      std::printf(
          "%-24s %9d %9d %6d %6s %6s %6s\n", j["name"].get<std::string>().c_str(),
          j["faces"].get<int>(), j["vertices"].get<int>(), j["components"].get<int>(),
          j.contains("parts") ? std::to_string(j["parts"].get<long>()).c_str() : "-",
          j.contains("adjacencies") ? std::to_string(j["adjacencies"].size()).c_str() : "-",
          j.contains("symmetries") ? std::to_string(j["symmetries"].get<long>()).c_str() : "-");
  }
  return k_ok;
}

}  // namespace

void add_info_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<InfoSettings>();
  CLI::App* cmd = root.add_subcommand("info", "Summarize a collection database");
  cmd->add_option("db", s->db, "Collection database")->required();
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->add_flag("--shapes", s->per_shape, "Also list every shape");
  cmd->callback([s, &action] { action = [s] { return run_info(*s); }; });
}

}  // namespace partsynth::cli

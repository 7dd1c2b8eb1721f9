// Tested by tests/coanalysis/clustering/coanalyze_cli_test.cpp (runs `partsynth eval` on the
// sample's gt/).

// `partsynth eval DB --gt DIR`: evaluate the database's co-segmentation (labeling accuracy,
// COSEG layout DIR/<shape>.seg) or its stored segmentation (Princeton benchmark layout
// DIR/<id>/<id>_<k>.seg: Rand Index, cut discrepancy, Hamming distance, consistency error).
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/evaluation/evaluate_segmentations.h"
#include "partsynth/coanalysis/evaluation/labeling_accuracy.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/io/ground_truth_labels.h"
#include "partsynth/store/database.h"

namespace partsynth::cli {
namespace {

namespace fs = std::filesystem;

struct EvalSettings {
  fs::path db;
  fs::path gt;
  fs::path label_names;
  bool json = false;
};

int run_labeling_eval(const EvalSettings& s, const Database& db) {
  const Collection c = db.load_collection();
  if (c.shapes.empty()) throw UsageError(s.db.string() + ": the collection has no shapes");
  // A COSEG-style set numbers each shape's .seg labels on its own and names them in a CSV next
  // to the folder: matching the raw numbers as one label set scores the wrong parts, silently.
  if (s.label_names.empty())
    for (const fs::path& csv : {s.gt / "labels.csv", s.gt.parent_path() / "labels.csv"})
      if (std::error_code ec; fs::is_regular_file(csv, ec)) {
        std::fprintf(stderr,
                     "warning: %s may name the ground-truth labels per shape; without "
                     "--label-names the raw .seg numbers are matched as one label set\n",
                     csv.string().c_str());
        break;
      }
  // True labels: raw .seg numbers, mapped through the CSV's names to collection-wide ids.
  const GroundTruthLabels gt = read_ground_truth_labels(c.shapes, s.gt, s.label_names);
  const std::vector<std::string>& true_names = gt.names;
  std::vector<std::vector<int>> predicted;
  for (const Shape& shape : c.shapes)
    predicted.emplace_back(shape.labels.data(), shape.labels.data() + shape.labels.size());
  const LabelingAccuracy acc =
      labeling_accuracy(collection_face_areas(c.shapes), predicted, gt.labels);
  const auto pred_name = [&](size_t p) {
    return p < c.labels.names.size() ? c.labels.names[p] : std::to_string(p);
  };
  if (s.json) {
    nlohmann::json per = nlohmann::json::array();
    for (size_t i = 0; i < c.shapes.size(); ++i)
      per.push_back({{"shape", c.shapes[i].name}, {"accuracy", acc.per_shape[i]}});
    nlohmann::json match = nlohmann::json::object();
    for (size_t p = 0; p < acc.matching.size(); ++p)
      match[pred_name(p)] = acc.matching[p] >= 0
                                ? nlohmann::json(true_names[static_cast<size_t>(acc.matching[p])])
                                : nlohmann::json(nullptr);
    std::printf("%s\n", nlohmann::json({{"database", s.db.string()},
                                        {"ground_truth", s.gt.string()},
                                        {"measure", "labeling accuracy"},
                                        {"overall", acc.overall},
                                        {"matching", match},
                                        {"shapes", per}})
                            .dump(2)
                            .c_str());
    return k_ok;
  }
  for (size_t i = 0; i < c.shapes.size(); ++i)
    std::printf("%-12s %6.2f%%\n", c.shapes[i].name.c_str(), 100 * acc.per_shape[i]);
  std::string match;
  for (size_t p = 0; p < acc.matching.size(); ++p)
    match += (match.empty() ? "" : ", ") + pred_name(p) + "=" +
             (acc.matching[p] >= 0 ? true_names[static_cast<size_t>(acc.matching[p])]
                                   : std::string("(none)"));
  std::printf("labeling accuracy over %zu shapes: %.2f%% (matching %s)\n", c.shapes.size(),
              100 * acc.overall, match.c_str());
  return k_ok;
}

/// PSB layout: the stored (current) segmentation against every human segmentation.
int run_segmentation_eval(const EvalSettings& s, const Database& db) {
  const SegmentationEvaluation ev = evaluate_stored_segmentations(db, s.gt);
  const auto row = [](const SegmentationScores& x) {
    return nlohmann::json{{"rand_index", x.rand_index},
                          {"hamming", x.hamming},
                          {"cut_discrepancy", x.cut_discrepancy},
                          {"gce", x.gce},
                          {"lce", x.lce}};
  };
  if (s.json) {
    nlohmann::json shapes = nlohmann::json::array(), cats = nlohmann::json::array();
    for (const auto& x : ev.shapes)
      shapes.push_back({{"shape", x.shape},
                        {"category", x.category},
                        {"segments", x.segments},
                        {"references", x.references},
                        {"scores", row(x.scores)}});
    for (const auto& x : ev.categories)
      cats.push_back({{"category", x.category}, {"shapes", x.shapes}, {"scores", row(x.mean)}});
    std::printf("%s\n", nlohmann::json({{"database", s.db.string()},
                                        {"ground_truth", s.gt.string()},
                                        {"measure", "segmentation"},
                                        {"overall", row(ev.overall)},
                                        {"categories", cats},
                                        {"shapes", shapes},
                                        {"notes", ev.notes}})
                            .dump(2)
                            .c_str());
    return k_ok;
  }
  std::printf("%-12s %6s %8s %8s %8s %8s\n", "category", "shapes", "1-RI", "hamming", "CD", "GCE");
  for (const auto& x : ev.categories)
    std::printf("%-12s %6d %8.4f %8.4f %8.4f %8.4f\n", x.category.c_str(), x.shapes,
                x.mean.rand_index, x.mean.hamming, x.mean.cut_discrepancy, x.mean.gce);
  std::printf("%-12s %6zu %8.4f %8.4f %8.4f %8.4f\n", "overall", ev.shapes.size(),
              ev.overall.rand_index, ev.overall.hamming, ev.overall.cut_discrepancy,
              ev.overall.gce);
  for (const auto& n : ev.notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  return k_ok;
}

int run_eval(const EvalSettings& s) {
  if (!fs::is_directory(s.gt)) throw InputError(s.gt.string(), "", "not a folder");
  Database db = Database::open(s.db);
  if (is_label_ground_truth_folder(s.gt)) return run_labeling_eval(s, db);
  return run_segmentation_eval(s, db);
}

}  // namespace

void add_eval_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<EvalSettings>();
  CLI::App* cmd = root.add_subcommand(
      "eval",
      "Evaluate against ground truth: labeling accuracy (COSEG: DIR/<shape>.seg) or the "
      "segmentation benchmark scores (PSB: DIR/<id>/<id>_<k>.seg)");
  cmd->add_option("db", s->db, "Collection database")->required();
  cmd->add_option("--gt", s->gt, "Ground-truth folder")->required();
  cmd->add_option("--label-names", s->label_names,
                  "CSV shape,label,name naming the ground-truth labels (COSEG: labels.csv)");
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->callback([s, &action] { action = [s] { return run_eval(*s); }; });
}

}  // namespace partsynth::cli

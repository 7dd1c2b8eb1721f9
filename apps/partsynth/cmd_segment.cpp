// Tested by tests/coanalysis/clustering/coanalyze_cli_test.cpp (runs `partsynth segment`).

// `partsynth segment DB --method ncuts --segments 8`: individual segmentation (thesis §4.2.2)
// of every shape of a collection database, stored for the co-analysis and `eval`.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/coanalysis/segmentation/segmentation_store.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/parse_number.h"

namespace partsynth::cli {
namespace {

struct SegmentSettings {
  std::filesystem::path db;
  std::string method = "auto";
  std::string segments = "auto";
  bool json = false;
  bool verbose = false;
};

int run_segment(const SegmentSettings& s) {
  SegmentationKey key;
  key.method = s.method;
  make_segmentation_algorithm(s.method);  // UsageError listing the methods
  if (s.segments == "auto") {
    key.n_segments = 0;
  } else {
    if (!parse_int(s.segments, key.n_segments))
      throw UsageError("--segments must be a positive integer or 'auto', got '" + s.segments + "'");
    if (key.n_segments < 1) throw UsageError("--segments must be >= 1, got " + s.segments);
  }
  if (segmentation_ignores_count(s.method)) key.n_segments = 0;
  Database db = Database::open(s.db);
  SegmentDatabaseReport report;
  {
    Progress progress("segment", static_cast<long>(db.list_shapes().size()));
    report = segment_database(db, key, &progress);
  }
  if (s.json) {
    nlohmann::json j = {
        {"database", s.db.string()},
        {"method", key.method},
        {"segments", key.n_segments > 0 ? nlohmann::json(key.n_segments) : nlohmann::json("auto")},
        {"computed", report.computed},
        {"reused", report.reused},
        {"notes", report.notes}};
    std::printf("%s\n", j.dump(2).c_str());
    return k_ok;
  }
  std::printf("%s: %d shapes segmented with %s (%d computed, %d unchanged)\n",
              s.db.string().c_str(), report.computed + report.reused, key.text().c_str(),
              report.computed, report.reused);
  if (s.verbose) {
    for (const std::string& note : report.notes) std::fprintf(stderr, "note: %s\n", note.c_str());
  } else if (!report.notes.empty()) {
    std::fprintf(stderr, "note: %zu shapes with notes (use --verbose), first: %s\n",
                 report.notes.size(), report.notes.front().c_str());
  }
  return k_ok;
}

}  // namespace

void add_segment_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<SegmentSettings>();
  CLI::App* cmd = root.add_subcommand(
      "segment", "Individual segmentation (thesis §4.2.2) of every shape, stored in the database");
  cmd->add_option("db", s->db, "Collection database")->required();
  std::string methods;
  for (const auto& n : segmentation_algorithm_names()) methods += (methods.empty() ? "" : ", ") + n;
  cmd->add_option("--method", s->method, "Segmentation method: " + methods)->capture_default_str();
  cmd->add_option("--segments", s->segments,
                  "Segments per shape, or 'auto' (the shape's label count when labeled, else 8; "
                  "ignored by labels, labels-split, components)")
      ->capture_default_str();
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->add_flag("-v,--verbose", s->verbose, "Print every note");
  cmd->callback([s, &action] { action = [s] { return run_segment(*s); }; });
}

}  // namespace partsynth::cli

// `partsynth import DIR -o DB`: read a collection folder or manifest into a collection database.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/progress.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/store/database.h"
#include "partsynth/store/import_collection.h"

namespace partsynth::cli {
namespace {

struct ImportSettings {
  std::filesystem::path input;
  std::filesystem::path db;
  std::filesystem::path label_names;
  bool no_labels = false;
  bool json = false;
};

/// Every face unlabeled and no label names: what --no-labels imports (for the co-analysis).
void drop_labels(Collection& c) {
  c.labels = LabelSet();
  for (Shape& sh : c.shapes) sh.labels = Eigen::VectorXi::Constant(sh.num_faces(), -1);
}

int run_import(const ImportSettings& s) {
  if (s.no_labels && !s.label_names.empty())
    throw UsageError("--no-labels and --label-names exclude each other");
  ImportOptions opt;
  opt.label_names_csv = s.label_names;
  // Read and validate everything first: a bad file stops the import before the database exists.
  Collection c;
  {
    Progress progress("read", static_cast<long>(list_collection(s.input).size()));
    c = read_collection(s.input, opt, &progress);
  }
  if (s.no_labels) drop_labels(c);
  // All or nothing: a new database appears only when complete, an existing one changes in one
  // transaction (import_collection_file).
  ImportReport report;
  {
    Progress progress("import", static_cast<long>(c.shapes.size()));
    report = import_collection_file(s.db, c, &progress);
  }
  const Database db = Database::open(s.db);
  long faces = 0;
  for (const Shape& sh : c.shapes) faces += sh.num_faces();
  if (s.json) {
    nlohmann::json j = {{"database", s.db.string()}, {"shapes", c.shapes.size()},
                        {"faces", faces},            {"written", report.written},
                        {"skipped", report.skipped}, {"labels", db.labels().names}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %zu shapes (%ld faces): %d written, %d unchanged\n", s.db.string().c_str(),
                c.shapes.size(), faces, report.written, report.skipped);
  }
  return k_ok;
}

}  // namespace

void add_import_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<ImportSettings>();
  CLI::App* cmd = root.add_subcommand(
      "import", "Import a collection folder (shapes/ + gt/, or meshes with .seg beside them) or a "
                "JSON manifest into a collection database");
  cmd->add_option("input", s->input, "Collection folder or manifest.json")->required();
  cmd->add_option("-o,--output", s->db, "Collection database (.psdb), created if missing")
      ->required();
  cmd->add_option("--label-names", s->label_names,
                  "CSV shape,label,name mapping each shape's label numbers to names");
  cmd->add_flag("--no-labels", s->no_labels,
                "Import every face unlabeled: ignore the label files (.seg) and the labels stored "
                "in the mesh files (they are still read and must be valid); for `coanalyze`");
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->callback([s, &action] { action = [s] { return run_import(*s); }; });
}

}  // namespace partsynth::cli

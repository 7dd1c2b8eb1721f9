// Tested by tests/cli/import_info_test.cpp (runs `partsynth import` as a user would).

// `partsynth import DIR -o DB`: read a collection folder or manifest, or a PartNet, ShapeNetCore
// or ShapeNet-Part folder (--format), into a collection database.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/progress.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/io/partnet_reader.h"
#include "partsynth/io/shapenet_part_reader.h"
#include "partsynth/io/shapenet_reader.h"
#include "partsynth/store/database.h"
#include "partsynth/store/import_collection.h"

namespace partsynth::cli {
namespace {

struct ImportSettings {
  std::filesystem::path input;
  std::filesystem::path db;
  std::filesystem::path label_names;
  std::string format = "folder";
  int level = -1;  ///< -1: not given (PartNet default 1)
  std::filesystem::path labels;
  std::string taxonomy;
  std::string category;
  std::filesystem::path meshes;
  bool align_bbox = false;
  std::string labels_from = "file";
  bool no_labels = false;
  bool json = false;
};

/// Every face unlabeled and no label names: what --no-labels imports (for the co-analysis).
void drop_labels(Collection& c) {
  c.labels = LabelSet();
  for (Shape& sh : c.shapes) sh.labels = Eigen::VectorXi::Constant(sh.num_faces(), -1);
}

/// The shapes of a stream as `import` writes them: counted (shapes, faces) and, with
/// --no-labels, every face unlabeled (drop_labels one shape at a time).
class ImportedShapes final : public ShapeStream {
 public:
  ImportedShapes(ShapeStream& in, bool no_labels) : in_(in), no_labels_(no_labels) {}
  const Shape* next() override {
    const Shape* s = in_.next();
    if (!s) return nullptr;
    ++shapes;
    faces += s->num_faces();
    if (!no_labels_) return s;
    unlabeled_ = *s;
    unlabeled_.labels = Eigen::VectorXi::Constant(s->num_faces(), -1);
    return &unlabeled_;
  }
  const LabelSet& labels() const override { return no_labels_ ? none_ : in_.labels(); }
  const std::string& family() const override { return in_.family(); }
  size_t size() const override { return in_.size(); }

  long shapes = 0, faces = 0;

 private:
  ShapeStream& in_;
  bool no_labels_;
  Shape unlabeled_;
  LabelSet none_;
};

std::set<std::string> split_ids(const std::string& list) {
  std::set<std::string> out;
  std::stringstream in(list);
  std::string id;
  while (std::getline(in, id, ','))
    if (!id.empty()) out.insert(id);
  return out;
}

/// Options that only some formats take.
void check_options(const ImportSettings& s) {
  const auto only = [&](bool given, const char* option,
                        std::initializer_list<const char*> formats) {
    if (!given) return;
    for (const char* f : formats)
      if (s.format == f) return;
    std::string list;
    for (const char* f : formats) list += (list.empty() ? "" : " or ") + std::string(f);
    throw UsageError(std::string(option) + " applies to --format " + list + ", not " + s.format);
  };
  if (s.format != "folder" && s.format != "partnet" && s.format != "shapenet" &&
      s.format != "shapenet-part")
    throw UsageError("--format must be folder, partnet, shapenet or shapenet-part, not '" +
                     s.format + "'");
  if (s.no_labels && !s.label_names.empty())
    throw UsageError("--no-labels and --label-names exclude each other");
  if (s.level >= 0 && !s.labels.empty())
    throw UsageError("--level and --labels exclude each other (a mapping names every label)");
  if (s.format == "shapenet-part" && s.meshes.empty())
    throw UsageError(
        "--format shapenet-part needs --meshes SHAPENETCORE_FOLDER (the meshes the "
        "points were sampled from)");
  only(s.level >= 0, "--level", {"partnet"});
  only(!s.labels.empty(), "--labels", {"partnet", "shapenet-part"});
  only(!s.taxonomy.empty(), "--taxonomy", {"shapenet", "shapenet-part"});
  only(!s.category.empty(), "--category", {"partnet"});
  only(!s.meshes.empty(), "--meshes", {"shapenet-part"});
  only(s.align_bbox, "--align-bbox", {"shapenet-part"});
  only(s.labels_from != "file", "--labels-from", {"folder", "shapenet"});
  only(!s.label_names.empty(), "--label-names", {"folder"});
}

ImportOptions import_options(const ImportSettings& s) {
  ImportOptions opt;
  opt.label_names_csv = s.label_names;
  opt.labels_from = parse_label_source(s.labels_from);
  return opt;
}

/// Read a dataset (--format partnet, shapenet, shapenet-part) whole: its reader matches labels
/// across the dataset's files before any shape is final.
DatasetCollection read_dataset(const ImportSettings& s) {
  const ImportOptions opt = import_options(s);
  if (s.format == "partnet") {
    PartNetOptions o;
    o.level = s.level >= 0 ? s.level : 1;
    o.mapping = s.labels;
    o.category = s.category;
    Progress progress("read", static_cast<long>(list_partnet(s.input).size()));
    return read_partnet(s.input, o, &progress);
  }
  if (s.format == "shapenet") {
    const std::set<std::string> taxonomy = split_ids(s.taxonomy);
    Progress progress("read", static_cast<long>(list_shapenet(s.input, taxonomy).size()));
    return read_shapenet(s.input, taxonomy, opt, &progress);
  }
  if (s.format == "shapenet-part") {
    ShapeNetPartOptions o;
    o.meshes = s.meshes;
    o.names = s.labels;
    o.align_bounding_box = s.align_bbox;
    o.taxonomy = split_ids(s.taxonomy);
    Progress progress("read", count_shapenet_part(s.input));
    return read_shapenet_part(s.input, o, &progress);
  }
  throw PreconditionError("read_dataset: not a dataset format: " + s.format);
}

int run_import(const ImportSettings& s) {
  check_options(s);
  // All or nothing: a new database appears only when complete, an existing one changes in one
  // transaction (import_collection_file), so a bad file found while importing leaves nothing.
  // A collection folder is read one shape at a time while it is written (one shape in memory);
  // a dataset is read whole first.
  ImportReport report;
  DatasetCollection d;
  long shapes = 0, faces = 0;
  if (s.format == "folder") {
    CollectionReader reader(open_collection_source(s.input), import_options(s));
    ImportedShapes imported(reader, s.no_labels);
    Progress progress("import", static_cast<long>(imported.size()));
    report = import_collection_file(s.db, imported, &progress);
    shapes = imported.shapes;
    faces = imported.faces;
  } else {
    d = read_dataset(s);
    Collection& c = d.collection;
    if (s.no_labels) drop_labels(c);
    Progress progress("import", static_cast<long>(c.shapes.size()));
    report = import_collection_file(s.db, c, &progress, d.meta);
    shapes = static_cast<long>(c.shapes.size());
    for (const Shape& sh : c.shapes) faces += sh.num_faces();
  }
  const Database db = Database::open(s.db);
  if (s.json) {
    nlohmann::json j = {
        {"database", s.db.string()}, {"shapes", shapes},          {"faces", faces},
        {"written", report.written}, {"skipped", report.skipped}, {"labels", db.labels().names}};
    if (!d.report.empty()) j["dataset"] = d.report;
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %ld shapes (%ld faces): %d written, %d unchanged\n", s.db.string().c_str(),
                shapes, faces, report.written, report.skipped);
    if (d.report.contains("ambiguous_fraction"))
      std::printf(
          "label transfer: %ld of %ld faces ambiguous (%.2f%%), %ld far from every point "
          "(%.2f%%)\n",
          d.report["ambiguous_faces"].get<long>(), d.report["faces"].get<long>(),
          100.0 * d.report["ambiguous_fraction"].get<double>(), d.report["far_faces"].get<long>(),
          100.0 * d.report["far_fraction"].get<double>());
  }
  return k_ok;
}

}  // namespace

void add_import_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<ImportSettings>();
  CLI::App* cmd = root.add_subcommand(
      "import",
      "Import a collection folder (shapes/ + gt/, or meshes with .seg beside them), a "
      "JSON manifest, or a PartNet / ShapeNetCore / ShapeNet-Part folder into a "
      "collection database");
  cmd->add_option("input", s->input, "Collection folder, manifest.json or dataset folder")
      ->required();
  cmd->add_option("-o,--output", s->db, "Collection database (.psdb), created if missing")
      ->required();
  cmd->add_option("--format", s->format,
                  "folder (default: meshes + .seg, or a manifest), partnet, shapenet "
                  "(ShapeNetCore v1/v2) or shapenet-part (point labels onto ShapeNetCore meshes)");
  cmd->add_option("--level", s->level,
                  "partnet: depth of the hierarchy the labels come from (default 1: "
                  "chair_back, chair_seat, chair_base, chair_arm for chairs)");
  cmd->add_option("--labels", s->labels,
                  "partnet: CSV path,label mapping hierarchy paths (table/regular_table/tabletop) "
                  "to labels, or a PartNet level file (Table-level-1.txt); shapenet-part: CSV "
                  "label,name naming the point labels");
  cmd->add_option("--taxonomy", s->taxonomy,
                  "shapenet, shapenet-part: comma-separated synset ids to import (e.g. "
                  "03001627,04379243)");
  cmd->add_option("--category", s->category,
                  "partnet: only annotations of this category (meta.json model_cat, e.g. Chair)");
  cmd->add_option("--meshes", s->meshes, "shapenet-part: the ShapeNetCore folder of the meshes");
  cmd->add_flag("--align-bbox", s->align_bbox,
                "shapenet-part: map each point cloud's bounding box onto its mesh's first");
  cmd->add_option("--labels-from", s->labels_from,
                  "color: labels from PLY face/vertex colours (or STL colours); material: from "
                  "OBJ materials (usemtl)");
  cmd->add_option("--label-names", s->label_names,
                  "CSV shape,label,name mapping each shape's label numbers to names");
  cmd->add_flag("--no-labels", s->no_labels,
                "Import every face unlabeled: ignore the label files (.seg) and the labels stored "
                "in the mesh files (they are still read and must be valid); for `coanalyze`");
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->callback([s, &action] { action = [s] { return run_import(*s); }; });
}

}  // namespace partsynth::cli

// Tested by tests/cli/export_all_test.cpp (runs `partsynth export` in every format).

// `partsynth export DB --shape NAME -o FILE`: write one shape as OBJ, PLY, GLB or OFF (by
// extension); `export DB --all -o DIR --format off|obj|ply|glb`: the whole collection as a
// folder that `import` reads back (meshes, .seg files, labels.csv, manifest.json).
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/progress.h"
#include "partsynth/io/dataset_collection.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/io/write_collection.h"
#include "partsynth/io/write_glb.h"
#include "partsynth/io/write_mesh_file.h"
#include "partsynth/store/database.h"
#include "partsynth_source_commit.h"

namespace partsynth::cli {
namespace {

struct ExportSettings {
  std::filesystem::path db;
  std::string shape;
  bool all = false;
  std::string format;
  bool force = false;
  std::filesystem::path out;
};

/// The GLB scene extras of an exported shape: what wrote it (version, source commit), from
/// which database, the stored analysis settings and what the import kept about the shape.
nlohmann::json provenance(const Database& db, const Shape& shape) {
  nlohmann::json settings = nlohmann::json::object(), shape_meta = nlohmann::json::object();
  // "analysis_settings": the settings hash of the stored analysis, "analysis_options" the same
  // settings as text (analyze); "segmentation": the stored segmentation's settings (segment /
  // coanalyze).
  for (const char* key : {"family", "analysis_settings", "analysis_options", "segmentation"})
    if (const auto v = db.meta(key)) settings[key] = *v;
  for (const char* field : {"shapenet_model_id", "shapenet_synset", "partnet_category"})
    if (const auto v = db.meta(shape_meta_key(shape.name, field))) shape_meta[field] = *v;
  nlohmann::json p = {
      {"partsynth_version", PARTSYNTH_VERSION},    {"source_commit", PARTSYNTH_SOURCE_COMMIT},
      {"database", db.path().filename().string()}, {"shape", shape.name},
      {"source_path", shape.source_path},          {"database_meta", settings}};
  if (!shape_meta.empty()) p["shape_meta"] = shape_meta;
  return {{"partsynth_export", p}};
}

int run_export(const ExportSettings& s) {
  Database db = Database::open(s.db);
  if (s.all) {
    if (!s.shape.empty()) throw UsageError("--all and --shape exclude each other");
    CollectionWriteOptions o;
    o.format = parse_mesh_format(s.format.empty() ? "ply" : s.format);
    o.force = s.force;
    o.glb_scene_extras = [&db](const Shape& shape) { return provenance(db, shape); };
    const Collection c = db.load_collection();
    {
      Progress progress("export", static_cast<long>(c.shapes.size()));
      write_collection(s.out, c, o, &progress);
    }
    long faces = 0;
    for (const Shape& sh : c.shapes) faces += sh.num_faces();
    std::printf("wrote %s (%zu shapes, %ld faces, %s)\n", s.out.string().c_str(), c.shapes.size(),
                faces, mesh_extension(o.format).c_str() + 1);
    return k_ok;
  }
  if (s.shape.empty()) throw UsageError("give --shape NAME (one shape) or --all (the collection)");
  if (!s.format.empty() && lower_extension(s.out) != std::string(".").append(s.format))
    throw UsageError("--format " + s.format + " does not match the output file " + s.out.string() +
                     " (one shape: the extension chooses the format)");
  Shape shape = db.load_shape(s.shape);
  if (lower_extension(s.out) == ".glb") {
    GlbOptions o;
    o.scene_extras = provenance(db, shape);
    write_glb(s.out, shape, db.labels(), o);
  } else {
    write_mesh_file(s.out, shape, db.labels());
  }
  std::printf("wrote %s (%d faces)\n", s.out.string().c_str(), shape.num_faces());
  return k_ok;
}

}  // namespace

void add_export_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<ExportSettings>();
  CLI::App* cmd = root.add_subcommand(
      "export",
      "Write a shape of the database as OBJ (+ .mtl), PLY, GLB or OFF (+ .seg), or the "
      "whole collection as a folder that import reads back");
  cmd->add_option("db", s->db, "Collection database")->required();
  cmd->add_option("-s,--shape", s->shape, "Shape name");
  cmd->add_flag("--all", s->all,
                "Every shape: -o is a new folder with shapes/, gt/*.seg, labels.csv and "
                "manifest.json");
  cmd->add_option("--format", s->format, "With --all: off, obj, ply (default) or glb");
  cmd->add_flag("--force", s->force, "With --all: replace the output folder when it exists");
  cmd->add_option("-o,--output", s->out,
                  "Output file (.obj, .ply, .glb, .off) or, with --all, folder")
      ->required();
  cmd->callback([s, &action] { action = [s] { return run_export(*s); }; });
}

}  // namespace partsynth::cli

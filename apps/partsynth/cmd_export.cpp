// `partsynth export DB --shape NAME -o FILE`: write one shape as OBJ, PLY or GLB (by extension).
#include <cstdio>
#include <filesystem>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/io/write_mesh_file.h"
#include "partsynth/store/database.h"

namespace partsynth::cli {
namespace {

struct ExportSettings {
  std::filesystem::path db;
  std::string shape;
  std::filesystem::path out;
};

int run_export(const ExportSettings& s) {
  Database db = Database::open(s.db);
  Shape shape = db.load_shape(s.shape);
  write_mesh_file(s.out, shape, db.labels());
  std::printf("wrote %s (%d faces)\n", s.out.string().c_str(), shape.num_faces());
  return k_ok;
}

}  // namespace

void add_export_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<ExportSettings>();
  CLI::App* cmd = root.add_subcommand("export", "Write a shape of the database as OBJ, PLY or GLB");
  cmd->add_option("db", s->db, "Collection database")->required();
  cmd->add_option("-s,--shape", s->shape, "Shape name")->required();
  cmd->add_option("-o,--output", s->out, "Output file: .obj, .ply or .glb")->required();
  cmd->callback([s, &action] { action = [s] { return run_export(*s); }; });
}

}  // namespace partsynth::cli

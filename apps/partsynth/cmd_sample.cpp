// Tested by tests/cli/collection_folder_test.cpp (runs `partsynth sample` into new and existing
// folders).

// `partsynth sample`: write a built-in sample collection (sample/) as a collection folder.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/progress.h"
#include "partsynth/io/write_sample_folder.h"
#include "partsynth/sample/generate.h"

namespace partsynth::cli {
namespace {

struct SampleSettings {
  std::string family = "chairs";
  int count = -1;
  uint64_t seed = 1;
  int resolution = 24;
  std::filesystem::path out;
  bool force = false;
  bool json = false;
  bool messy = false;
  int messy_level = -1;  ///< -1: not given (2 with --messy)
  std::string defects;   ///< "" = all
};

int run_sample(const SampleSettings& s) {
  auto family = sample::parse_family(s.family);
  if (!family)
    throw UsageError("unknown family '" + s.family +
                     "' (expected chairs, vases, candelabra or airplanes)");
  if (s.count == 0 || s.count < -1) throw UsageError("--count must be positive");
  if (s.resolution < 6 || s.resolution > 256)
    throw UsageError("--resolution must be between 6 and 256");
  sample::SampleOptions opt;
  opt.count = s.count;
  opt.seed = s.seed;
  opt.resolution = s.resolution;
  if (s.messy || s.messy_level >= 0 || !s.defects.empty()) {
    if (s.messy_level > 3 || s.messy_level < -1)
      throw UsageError("--messy-level must be 0, 1, 2 or 3");
    opt.messy.level = s.messy_level >= 0 ? s.messy_level : 2;
    if (!s.defects.empty()) {
      try {
        opt.messy.defects = sample::parse_defects(s.defects);
      } catch (const UsageError& e) {
        throw UsageError(std::string("--defects: ") + e.what());
      }
    }
  }
  // One shape in memory at a time: generated, written, dropped (10,000 chairs would hold 0.9 GB).
  const int count = sample::checked_count(*family, opt);
  const std::string family_name = sample::family_name(*family);
  const LabelSet labels = sample::family_labels(*family);
  long faces = 0;
  Progress progress("write", count);
  write_sample_folder(
      s.out, family_name, labels, count,
      [&](int i) {
        Shape shape = sample::generate_collection_shape(*family, opt, labels, i);
        faces += shape.num_faces();
        return shape;
      },
      s.force, &progress);
  progress.done();
  if (s.json) {
    nlohmann::json j = {{"family", family_name},  {"shapes", count}, {"faces", faces},
                        {"labels", labels.names}, {"seed", s.seed},  {"output", s.out.string()}};
    if (opt.messy.active()) {
      nlohmann::json d = nlohmann::json::array();
      for (sample::Defect x : sample::all_defects())
        if (opt.messy.has(x)) d.push_back(sample::defect_name(x));
      j["messy"] = {{"level", opt.messy.level}, {"defects", d}};
    }
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("wrote %d %s (%ld faces, labels:", count, family_name.c_str(), faces);
    for (const auto& n : labels.names) std::printf(" %s", n.c_str());
    std::printf(
        ")%s to %s\n",
        opt.messy.active() ? (", messy level " + std::to_string(opt.messy.level)).c_str() : "",
        s.out.string().c_str());
  }
  return k_ok;
}

}  // namespace

void add_sample_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<SampleSettings>();
  CLI::App* cmd = root.add_subcommand(
      "sample",
      "Write a built-in procedural sample collection (chairs, vases, candelabra, airplanes)");
  cmd->add_option("-f,--family", s->family, "chairs | vases | candelabra | airplanes")
      ->capture_default_str();
  cmd->add_option("-n,--count", s->count,
                  "Number of shapes (default: the thesis's size: 400 chairs, 300 vases, 28 "
                  "candelabra, 15 airplanes)");
  cmd->add_option("--seed", s->seed, "Random seed (same seed, same collection)")
      ->capture_default_str();
  cmd->add_option("--resolution", s->resolution, "Segments around curved parts")
      ->capture_default_str();
  cmd->add_option("-o,--output", s->out, "Output collection folder")->required();
  cmd->add_flag("--messy", s->messy,
                "Make the shapes look like repository models (split parts, bolts, unwelded seams, "
                "flipped faces, slivers, …; labels kept; docs/SAMPLE.md)");
  cmd->add_option("--messy-level", s->messy_level,
                  "0 clean, 1 light, 2 typical repository model (the --messy default), 3 heavy");
  cmd->add_option(
      "--defects", s->defects,
      "Comma-separated defects to apply (default all): split, small-parts, seams, flip, "
      "internal, double-sided, non-manifold, slivers, dense, transform, extra-parts, "
      "missing-parts");
  cmd->add_flag("--force", s->force, "Replace the output folder if it exists");
  cmd->add_flag("--json", s->json, "Report as JSON");
  cmd->callback([s, &action] { action = [s] { return run_sample(*s); }; });
}

}  // namespace partsynth::cli

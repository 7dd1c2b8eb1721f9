// Tested by tests/synth/cli_test.cpp (runs `partsynth synth --script`).

// `partsynth synth DB --script FILE.json -o OUT.glb`: replay a synthesis script (the steps a
// viewer would send, docs/SCRIPT.md) and write the resulting shape (thesis §4.4–4.5).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/session_context.h"
#include "partsynth/synth/export_session_shape.h"
#include "partsynth/synth/synth_script.h"

namespace partsynth::cli {
namespace {

struct SynthSettings {
  std::filesystem::path db;
  std::filesystem::path script;
  std::filesystem::path out;
  bool json = false;
  std::string up = "y";  ///< the up axis the database was analyzed with (analyze --up)
};

void print_step(const StepReport& r, const CollectionContext& ctx) {
  const nlohmann::json& j = r.result;
  std::printf("step %d %s", r.index, r.op.c_str());
  if (r.op == "select_shape") {
    std::printf(": %s (%d parts, %d edges)", j["shape"].get<std::string>().c_str(),
                j["parts"].get<int>(), j["edges"].get<int>());
  } else if (r.op == "select_edge") {
    std::printf(": parts %d:%d, relation %s", j["moving"].get<int>(), j["anchor"].get<int>(),
                j["relation"].is_null() ? "-" : j["relation"].get<std::string>().c_str());
  } else if (r.op == "set_parameters" || r.op == "gizmo") {
    std::printf(": parameters %s, %zu edge(s), %zu OBB(s) moved", j["parameters"].dump().c_str(),
                j["edges"].size(), j["moves"].size());
  } else if (r.op == "best_fit") {
    std::printf(":");
    for (const auto& f : j)
      std::printf(" %s (%.4g)", f["name"].get<std::string>().c_str(), f["distance"].get<double>());
  } else if (r.op == "exchange") {
    double gap = 0, surface = 0, kmin = 1e300, kmax = 0, rmin = 1e300, rmax = 0;
    int out_of_proportion = 0;
    for (const auto& q : j["quality"]) {
      gap = std::max(gap, q["center_gap"].get<double>());
      surface = std::max(surface, q["surface_gap"].get<double>());
      kmin = std::min(kmin, q["scale"].get<double>());
      kmax = std::max(kmax, q["scale"].get<double>());
      const auto& pr = q["proportions"];
      rmin = std::min(rmin, pr["size_ratio"].get<double>());
      rmax = std::max(rmax, pr["size_ratio"].get<double>());
      out_of_proportion += pr["out_of_proportion"].get<bool>() ? 1 : 0;
    }
    std::printf(": %zu part(s) from %s", j["new_parts"].size(),
                j["donor"].get<std::string>().c_str());
    if (!j["quality"].empty()) {
      const auto& q0 = j["quality"][0];
      std::printf(", scaled %.3g", kmin);
      if (kmax > kmin) std::printf("-%.3g", kmax);
      std::printf(" (%s), %.3g", q0["scale_mode"].get<std::string>().c_str(), rmin);
      if (rmax > rmin) std::printf("-%.3g", rmax);
      std::printf(" the size of the part it sits on");
      const auto& range = q0["proportions"]["size_ratio_range"];
      if (!range[0].is_null())
        std::printf(" (collection %.3g-%.3g)", range[0].get<double>(), range[1].get<double>());
      if (out_of_proportion) std::printf(", %d out of proportion", out_of_proportion);
    }
    std::printf(", max contact gap %.2g, max surface gap %.2g of the diagonal", gap, surface);
  } else if (r.op == "export") {
    std::printf(": %s", j["path"].get<std::string>().c_str());
  }
  std::printf("\n");
  for (const std::string& n : r.notices)
    std::fprintf(stderr, "notice: step %d: %s\n", r.index, n.c_str());
  (void)ctx;
}

int run_synth(const SynthSettings& s) {
  std::string ext = s.out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".ply" && ext != ".glb")
    throw UsageError("-o must name a .obj, .ply or .glb file (got '" + s.out.string() + "')");
  const Script script = load_script(s.script);  // validated before anything runs
  const auto ctx = open_session_context(s.db, s.up);
  Session session(ctx);
  const ScriptRun run = run_script(session, script, std::filesystem::current_path());
  if (!session.has_shape()) throw UsageError(s.script.string() + ": the script selects no shape");
  // Everything succeeded: now write.
  write_exports(run, *ctx);
  export_session_shape(s.out, session.shape(), *ctx);
  if (s.json) {
    nlohmann::json steps = nlohmann::json::array();
    for (const StepReport& r : run.steps) steps.push_back(step_report_to_json(r));
    std::printf("%s\n", nlohmann::json({{"steps", steps},
                                        {"output", s.out.string()},
                                        {"faces", session.shape().mesh().num_faces()},
                                        {"parts", session.shape().num_parts()}})
                            .dump(2)
                            .c_str());
    return k_ok;
  }
  for (const StepReport& r : run.steps) print_step(r, *ctx);
  std::printf("wrote %s (%d faces, %d parts)\n", s.out.string().c_str(),
              session.shape().mesh().num_faces(), session.shape().num_parts());
  return k_ok;
}

}  // namespace

void add_synth_command(CLI::App& root, const GlobalOptions&, Action& action) {
  auto s = std::make_shared<SynthSettings>();
  CLI::App* cmd = root.add_subcommand(
      "synth",
      "Replay a synthesis script (docs/SCRIPT.md) and write the resulting shape (thesis §4.5)");
  cmd->add_option("db", s->db, "Analyzed collection database")->required();
  cmd->add_option("--script", s->script, "Script of steps (JSON)")->required();
  cmd->add_option("-o,--output", s->out, "Output file: .obj, .ply or .glb")->required();
  cmd->add_option("--up", s->up, "Up axis the database was analyzed with (as analyze --up)")
      ->capture_default_str();
  cmd->add_flag("--json", s->json, "Print the steps' results as JSON");
  cmd->callback([s, &action] { action = [s] { return run_synth(*s); }; });
}

}  // namespace partsynth::cli

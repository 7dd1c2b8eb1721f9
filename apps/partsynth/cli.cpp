#include "partsynth/cli.h"

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/core/progress.h"

namespace partsynth::cli {

int run(int argc, char** argv) {
  CLI::App app{
      "partsynth: co-analysis, parameterization, exploration and synthesis of 3D shape "
      "collections (Leimer 2016)"};
  app.require_subcommand(1);
  app.fallthrough();
  GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "No progress bars or notices on stderr");
  app.set_version_flag("--version", "partsynth 0.1.0");

  Action action;
  add_sample_command(app, global, action);
  add_import_command(app, global, action);
  add_info_command(app, global, action);
  add_export_command(app, global, action);
  add_analyze_command(app, global, action);
  add_relations_command(app, global, action);
  add_explore_command(app, global, action);
  add_synth_command(app, global, action);
  add_coanalyze_command(app, global, action);
  add_eval_command(app, global, action);
  add_serve_command(app, global, action);
  add_features_command(app, global, action);
  add_segment_command(app, global, action);
  add_remix_command(app, global, action);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? k_ok : k_usage_error;
  }
  set_progress_enabled(!global.quiet);
  try {
    return action ? action() : k_usage_error;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return k_input_error;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return k_usage_error;
  } catch (const StoreError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return k_store_error;
  } catch (const PreconditionError& e) {
    std::fprintf(stderr, "internal error (a broken precondition, please report it): %s\n",
                 e.what());
    return k_internal_error;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "internal error (a numerical failure, please report it): %s\n", e.what());
    return k_internal_error;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return k_internal_error;
  }
}

int run(const std::vector<std::string>& args) {
  std::vector<std::string> storage{"partsynth"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(storage.size());
  for (auto& s : storage) argv.push_back(s.data());
  return run(static_cast<int>(argv.size()), argv.data());
}

}  // namespace partsynth::cli

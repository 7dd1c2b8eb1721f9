#include "partsynth/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "partsynth/core/error.h"

namespace partsynth::cli {

int run(int argc, char** argv) {
  CLI::App app{"partsynth: co-analysis, parameterization, exploration and synthesis of 3D shape collections"};
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? k_ok : k_usage_error;
  }
  return k_ok;
}

int run(const std::vector<std::string>& args) {
  std::vector<std::string> storage{"partsynth"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  return run(static_cast<int>(argv.size()), argv.data());
}

}  // namespace partsynth::cli

#pragma once
/// The partsynth CLI as a callable function (tests run it in-process).
#include <string>
#include <vector>

namespace partsynth::cli {

/// Exit codes, distinct per error kind.
enum ExitCode : int {
  k_ok = 0,
  k_internal_error = 1,  ///< a bug or an unexpected failure (PreconditionError, NumericalError, …)
  k_usage_error = 2,     ///< bad command line
  k_input_error = 3,     ///< bad input file or data
  k_store_error = 4,     ///< database cannot be used (version, corruption)
};

/// Run the CLI with the given arguments (argv[0] is the program name).
int run(int argc, char** argv);
/// Convenience: run with a vector of arguments (without the program name).
int run(const std::vector<std::string>& args);

}  // namespace partsynth::cli

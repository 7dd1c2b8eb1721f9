#pragma once
// Running the built `partsynth` binary from tests, as a user would, capturing output and exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace partsynth::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

inline std::filesystem::path cli_binary() {
  return std::filesystem::path(PARTSYNTH_BINARY_DIR) / "apps" / "partsynth" / "partsynth";
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// A path quoted for the shell.
inline std::string q(const std::filesystem::path& p) { return shell_quote(p.string()); }

/// Run `partsynth ARGS` (arguments are quoted for the shell), stdin from /dev/null.
inline CliResult run_cli(const std::string& args_quoted, const std::filesystem::path& scratch) {
  const auto err_file = scratch / "stderr.txt";
  std::string cmd = shell_quote(cli_binary().string()) + " " + args_quoted + " </dev/null 2>" +
                    shell_quote(err_file.string());
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

}  // namespace partsynth::testing

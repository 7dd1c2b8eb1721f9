// `partsynth serve` as a user runs it (the built binary): the "serving URL?token=" line, a
// request, SIGTERM/SIGINT stopping it with exit 0, a token from PARTSYNTH_TOKEN, and the errors
// for a non-database file and a busy port.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "run_cli.h"
#include "server_fixture.h"

namespace partsynth::server_test {
namespace {

#define REQUIRE_BINARY()                                                         \
  do {                                                                           \
    if (!std::filesystem::exists(testing::cli_binary()))                         \
      GTEST_SKIP() << "partsynth binary not built at " << testing::cli_binary(); \
  } while (0)

/// A running `partsynth serve` child with its stdout.
struct ServeProcess {
  pid_t pid = -1;
  FILE* out = nullptr;
  /// Runs `partsynth --quiet serve ARGS`, stderr into `err_file` when given.
  explicit ServeProcess(const std::vector<std::string>& args,
                        const std::filesystem::path& err_file = {}) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid = fork();
    if (pid == 0) {
      dup2(fds[1], STDOUT_FILENO);
      if (!err_file.empty() && !std::freopen(err_file.c_str(), "w", stderr)) _exit(126);
      close(fds[0]);
      close(fds[1]);
      std::vector<std::string> storage{testing::cli_binary().string(), "--quiet", "serve"};
      storage.insert(storage.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : storage) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(fds[1]);
    out = fdopen(fds[0], "r");
  }
  /// The first stdout line ("" at end of file).
  std::string line() {
    char buf[512];
    return out && std::fgets(buf, sizeof buf, out) ? std::string(buf) : std::string();
  }
  /// Signal and wait; the exit code (−1 unless it exited).
  int stop(int sig) {
    kill(pid, sig);
    return wait_exit();
  }
  int wait_exit() {
    int status = 0;
    waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~ServeProcess() {
    if (pid > 0) stop(SIGKILL);
    if (out) std::fclose(out);
  }
};

TEST(ServeCli, PrintsTheUrlServesAndStopsOnSignals) {
  REQUIRE_BINARY();
  for (int sig : {SIGTERM, SIGINT}) {
    ServeProcess p({testing::sample_db(true).string(), "--port", "0"});
    const std::string first = p.line();
    std::smatch m;
    ASSERT_TRUE(std::regex_match(
        first, m, std::regex(R"(serving http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]{32})\n)")))
        << first;
    httplib::Client c("127.0.0.1", std::stoi(m[1]));
    EXPECT_EQ(c.Get("/api/collection")->status, 401) << "the API needs the announced token";
    c.set_bearer_token_auth(m[2]);
    const auto r = c.Get("/api/collection");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(nlohmann::json::parse(r->body)["shapes"].size(), 30u);
    EXPECT_EQ(p.stop(sig), 0) << "signal " << sig;
    EXPECT_EQ(p.line(), "") << "exactly one line on stdout";
  }
}

TEST(ServeCli, TakesItsTokenFromTheEnvironmentForANetworkHost) {
  REQUIRE_BINARY();
  const std::string token = "given-token_0123456789";
  setenv("PARTSYNTH_TOKEN", token.c_str(), 1);  // the child inherits it; not on its command line
  ServeProcess p({testing::sample_db(true).string(), "--host", "0.0.0.0", "--port", "0"});
  unsetenv("PARTSYNTH_TOKEN");
  const std::string first = p.line();
  std::smatch m;
  ASSERT_TRUE(
      std::regex_match(first, m, std::regex(R"(serving http://0\.0\.0\.0:(\d+)/\?token=(.*)\n)")))
      << first;
  EXPECT_EQ(m[2], token);
  httplib::Client c("127.0.0.1", std::stoi(m[1]));
  EXPECT_EQ(c.Get("/api/collection")->status, 401);
  c.set_bearer_token_auth(token);
  EXPECT_EQ(c.Get("/api/collection")->status, 200);
  EXPECT_EQ(p.stop(SIGTERM), 0);
}

TEST(ServeCli, RefusesNonDatabasesAndBusyPorts) {
  REQUIRE_BINARY();
  const auto dir = testing::scratch_dir();
  std::ofstream(dir / "notes.psdb") << "not a database\n";
  const auto bad = testing::run_cli("serve " + testing::q(dir / "notes.psdb") + " --port 0", dir);
  EXPECT_EQ(bad.exit_code, 4);
  EXPECT_NE(bad.err.find("not a partsynth database"), std::string::npos) << bad.err;

  // A busy port: no "serving" line (a server that did bind is killed by ~ServeProcess), exit 2.
  TestServer busy(testing::sample_db(true));
  ServeProcess p({testing::sample_db(true).string(), "--port", std::to_string(busy.port())},
                 dir / "err.txt");
  EXPECT_EQ(p.line(), "");
  EXPECT_EQ(p.wait_exit(), 2);
  std::stringstream err;
  err << std::ifstream(dir / "err.txt").rdbuf();
  EXPECT_NE(err.str().find("cannot listen on 127.0.0.1:" + std::to_string(busy.port())),
            std::string::npos)
      << err.str();
}

}  // namespace
}  // namespace partsynth::server_test

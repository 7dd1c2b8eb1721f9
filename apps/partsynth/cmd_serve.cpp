// Tested by tests/server/serve_cli_test.cpp (starts `partsynth serve` as a user would).

// `partsynth serve DB [--host H] [--port P] [--token T] [--web DIR] [--node-modules DIR]`: the
// HTTP server of the browser viewer (docs/API.md; thesis §5.4's interface over §4.4–4.5's
// exploration and synthesis). Prints one line "serving http://HOST:PORT/?token=TOKEN" once it
// listens (the token is generated unless --token or PARTSYNTH_TOKEN gives one; a non-loopback
// --host needs one: docs/API.md "Trust model"); SIGINT / SIGTERM stop it cleanly.
#include <pthread.h>
#include <signal.h>
#include <time.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "partsynth/cli.h"
#include "partsynth/commands.h"
#include "partsynth/core/error.h"
#include "partsynth/store/database.h"
#include "partsynth/up_axis.h"
#include "server/server.h"

namespace partsynth::cli {
namespace {

struct ServeSettings {
  server::ServerOptions options;
  std::string up = "y";
};

/// Blocks SIGINT and SIGTERM for this thread (and the threads it starts) while alive, so that a
/// watcher thread can sigwait for them; restores the previous mask.
class BlockStopSignals {
 public:
  BlockStopSignals() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &previous_);
  }
  ~BlockStopSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  const sigset_t& set() const { return set_; }

 private:
  sigset_t set_, previous_;
};

int run_serve(ServeSettings& s, const GlobalOptions& global) {
  server::check_trust_settings(s.options.host, s.options.token);  // before any file is made
  s.options.features.up = parse_up_axis(s.up);
  if (!std::filesystem::exists(s.options.db)) {
    Database::create_or_open(s.options.db);  // an empty collection to upload shapes into
    if (!global.quiet)
      std::fprintf(stderr, "notice: created an empty database %s\n", s.options.db.c_str());
  }
  {
    const auto web = s.options.web_dir.empty() ? server::default_web_dir() : s.options.web_dir;
    const auto three = s.options.node_modules_dir.empty() ? server::default_node_modules_dir()
                                                          : s.options.node_modules_dir;
    for (const std::string& f : server::missing_viewer_files(web, three))
      std::fprintf(stderr,
                   "warning: the viewer's file %s is missing: the browser viewer will not load "
                   "(install with `cmake --install`, or pass --web DIR / --node-modules DIR); "
                   "the API is served\n",
                   f.c_str());
  }
  const BlockStopSignals blocked;  // before any server thread starts
  server::ViewerServer srv(s.options);
  srv.bind();
  std::atomic<bool> done{false};
  std::thread watcher([&] {
    const timespec tick{0, 100'000'000};
    bool stopping = false;
    while (!done) {
      stopping = sigtimedwait(&blocked.set(), nullptr, &tick) > 0 || stopping;
      if (stopping) srv.stop();  // repeated: a signal may come before listen() runs
    }
  });
  // Build the /api/collection answer (it reads every shape: 1.3 s for 400 chairs) before the
  // URL is announced, so a browser's first page load does not wait for it.
  try {
    (void)srv.state().collection.collection_json();
  } catch (const std::exception&) {
    // the first request reports the problem as a JSON error
  }
  std::printf("serving %s\n", srv.url().c_str());
  std::fflush(stdout);
  if (!global.quiet) {
    const auto ctx = srv.state().collection.context();
    std::fprintf(
        stderr, "%s: %s; %zu static files; Ctrl-C stops\n", s.options.db.c_str(),
        ctx ? (std::to_string(ctx->num_shapes()) + " analyzed shapes").c_str() : "not analyzed",
        srv.state().files.size());
  }
  srv.listen();  // returns after stop()
  done = true;
  watcher.join();
  return k_ok;
}

}  // namespace

void add_serve_command(CLI::App& root, const GlobalOptions& global, Action& action) {
  auto s = std::make_shared<ServeSettings>();
  CLI::App* cmd = root.add_subcommand(
      "serve", "Serve the browser viewer and its JSON API over a collection (docs/API.md)");
  cmd->add_option("db", s->options.db, "Collection database (.psdb)")->required();
  cmd->add_option("--host", s->options.host, "Address to listen on")->capture_default_str();
  cmd->add_option("--port", s->options.port, "Port (0: any free port)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--token", s->options.token,
                  "Access token the API requires (default: a random one, printed in the URL; "
                  "required with a non-loopback --host)")
      ->envname("PARTSYNTH_TOKEN");
  cmd->add_option("--web", s->options.web_dir,
                  "Viewer folder (default: PREFIX/share/partsynth/web when installed, else the "
                  "source tree's web/)");
  cmd->add_option("--node-modules", s->options.node_modules_dir,
                  "node_modules with three.js (default: PREFIX/share/partsynth/node_modules when "
                  "installed, else the source tree's)");
  cmd->add_option("--up", s->up, "Up axis the database was analyzed with (as analyze --up)")
      ->capture_default_str();
  cmd->callback([s, &global, &action] { action = [s, &global] { return run_serve(*s, global); }; });
}

}  // namespace partsynth::cli

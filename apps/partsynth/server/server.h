#pragma once
/// `partsynth serve`: the HTTP server of the browser viewer (docs/API.md). It serves the viewer's
/// files and a JSON API over one collection database: the collection, meshes, exploration
/// sessions driven by script steps (thesis §4.4–4.5, docs/SCRIPT.md) and background jobs.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "server/http.h"

#include "partsynth/graph/spatial_features.h"
#include "server/client_limits.h"
#include "server/collection_state.h"
#include "server/connection_stream.h"
#include "server/encoded_mesh_cache.h"
#include "server/http_server.h"
#include "server/job_runner.h"
#include "server/remix_job.h"
#include "server/request_guard.h"
#include "server/session_store.h"
#include "server/static_files.h"
#include "server/upload_reader.h"

namespace partsynth::server {

struct ServerOptions {
  std::filesystem::path db;
  std::string host = "127.0.0.1";
  int port = 8080;                         ///< 0: any free port
  std::filesystem::path web_dir;           ///< empty: default_web_dir()
  std::filesystem::path node_modules_dir;  ///< empty: default_node_modules_dir()
  SpatialFeatureOptions features;          ///< the settings the database is analyzed with (--up)
  /// The access token every /api request must carry (docs/API.md "Trust model"); empty: a
  /// random one is generated (allowed only on a loopback host, see check_trust_settings).
  std::string token;
  ClientLimitOptions clients;   ///< per-client connection and request-rate limits
  ConnectionTimeouts timeouts;  ///< header / body / keep-alive deadlines
  /// Worker threads: many more than a client may hold connections (clients.connections).
  size_t threads = 96;
  /// Longest time an uploaded mesh file may take to read (UploadReader).
  std::chrono::milliseconds upload_read_time{20000};
  /// How often a running job's per-shape counter is read into its status (GET /api/jobs/{id}).
  std::chrono::milliseconds progress_interval{100};
};

/// The viewer folder and the node_modules holding three.js: those of the source tree this binary
/// was built from when it runs from its build folder, else those installed beside it
/// (PREFIX/share/partsynth/web and PREFIX/share/partsynth/node_modules for PREFIX/bin/partsynth,
/// the layout of `cmake --install`).
std::filesystem::path default_web_dir();
std::filesystem::path default_node_modules_dir();

/// The files the viewer cannot work without (web/index.html, three.js's three.module.js) that do
/// not exist under these folders; empty when the viewer is complete.
std::vector<std::string> missing_viewer_files(const std::filesystem::path& web_dir,
                                              const std::filesystem::path& node_modules_dir);

/// Everything the routes share.
struct ServerState {
  explicit ServerState(const ServerOptions& options);
  CollectionState collection;
  mutable EncodedMeshCache meshes;  ///< of `collection`'s shapes (thread-safe)
  SessionStore sessions;
  StaticFiles files;
  UploadReader uploads;
  RemixStore remixes;  ///< the remix jobs' outputs (GLBs, thumbnails, remix.json)
  std::chrono::milliseconds progress_interval;  ///< ServerOptions::progress_interval
  JobRunner jobs;  ///< last: its destructor waits for a job that still uses the others
};

class ViewerServer {
 public:
  /// Open the database (@throws StoreError when it is not a partsynth database) and set up
  /// the routes. @throws UsageError for settings check_trust_settings refuses.
  explicit ViewerServer(ServerOptions options);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  /// Bind host:port; returns the port (the chosen one for port 0).
  /// @throws UsageError "cannot listen on HOST:PORT (in use?)" when binding fails.
  int bind();
  /// Answer requests until stop() (from any thread or a signal-watching thread).
  void listen();
  /// Stop a listening server (no effect before listen() started: call again, see running()).
  void stop();
  /// True while listen() answers requests.
  bool running() const { return http_.is_running(); }
  /// Answer raw HTTP/1.1 request bytes in-process (HttpServer::answer_in_process): the request
  /// fuzzer and tests drive every route without a socket. Before bind(), the Host accepted is
  /// the configured port's (ServerOptions::port).
  std::string answer_in_process(const std::string& raw) { return http_.answer_in_process(raw); }
  /// "http://HOST:PORT/?token=TOKEN" once bound: the page's URL with its access token.
  std::string url() const;
  /// "http://HOST:PORT" once bound.
  std::string origin() const;
  /// The access token (given or generated).
  const std::string& token() const { return options_.token; }
  ServerState& state() { return *state_; }

 private:
  ServerOptions options_;
  std::unique_ptr<ServerState> state_;
  ClientLimits clients_;
  HttpServer http_;
  std::unique_ptr<RequestGuard> guard_;
  int port_ = -1;
};

}  // namespace partsynth::server

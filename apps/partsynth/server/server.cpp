// Tested by tests/server/serve_cli_test.cpp (the server started as `partsynth serve`).
#include "server/server.h"

#include <sys/socket.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/io/file_bytes.h"
#include "server/access_token.h"
#include "server/routes.h"

namespace partsynth::server {

namespace {

namespace fs = std::filesystem;

/// True when the running executable lies inside the build folder it was built in.
bool running_from_build_tree() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return true;
  const fs::path build = fs::weakly_canonical(PARTSYNTH_BUILD_DIR, ec);
  if (ec) return true;
  const auto [b, e] = std::mismatch(build.begin(), build.end(), exe.begin(), exe.end());
  return b == build.end();
}

/// PREFIX/share/partsynth for an executable installed as PREFIX/bin/partsynth.
fs::path installed_data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path().parent_path() / "share" / "partsynth";
}

}  // namespace

std::filesystem::path default_web_dir() {
  return running_from_build_tree() ? fs::path(PARTSYNTH_WEB_DIR) : installed_data_dir() / "web";
}
std::filesystem::path default_node_modules_dir() {
  return running_from_build_tree() ? fs::path(PARTSYNTH_NODE_MODULES_DIR)
                                   : installed_data_dir() / "node_modules";
}

std::vector<std::string> missing_viewer_files(const std::filesystem::path& web_dir,
                                              const std::filesystem::path& node_modules_dir) {
  std::vector<std::string> missing;
  for (const fs::path& f :
       {web_dir / "index.html", node_modules_dir / "three" / "build" / "three.module.js"})
    if (!fs::is_regular_file(f)) missing.push_back(f.string());
  return missing;
}

ServerState::ServerState(const ServerOptions& o)
    : collection(o.db, o.features),
      files(o.web_dir.empty() ? default_web_dir() : o.web_dir,
            o.node_modules_dir.empty() ? default_node_modules_dir() : o.node_modules_dir),
      uploads(o.upload_read_time),
      progress_interval(o.progress_interval) {}

namespace {

/// A whitelisted static file (docs/API.md "Static files"); false when there is none.
bool serve_static(StaticFiles& files, const httplib::Request& req, httplib::Response& res) {
  const auto file = files.find(req.path);
  if (!file) return false;
  std::string bytes;
  try {
    bytes = read_file_bytes(file->path);
  } catch (const InputError&) {
    return false;  // removed since the walk
  }
  // three.js files change only with package-lock.json: let the browser keep them for an hour;
  // the viewer's own files are revalidated on every load (they change while developing).
  const bool library = req.path.rfind("/node_modules/", 0) == 0;
  res.set_header("Cache-Control", library ? "public, max-age=3600" : "no-cache");
  res.set_content(bytes, file->mime);
  res.status = 200;
  return true;
}

/// The settings checked, and the token generated when none is given.
ServerOptions checked(ServerOptions o) {
  check_trust_settings(o.host, o.token);
  if (o.token.empty()) o.token = generate_access_token();
  if (o.threads <= static_cast<size_t>(std::max(o.clients.connections, 1)))
    throw UsageError("the server needs more worker threads (" + std::to_string(o.threads) +
                     ") than connections one client may hold (" +
                     std::to_string(o.clients.connections) + ")");
  return o;
}

}  // namespace

ViewerServer::ViewerServer(ServerOptions options)
    : options_(checked(std::move(options))),
      state_(std::make_unique<ServerState>(options_)),
      clients_(options_.clients),
      http_(options_.timeouts, clients_, options_.threads) {
  http_.set_payload_max_length(k_mesh_body_limit);
  // A slider streams small requests: without TCP_NODELAY each answer waits for a delayed ACK
  // (~40 ms), and httplib's default of 5 requests per connection keeps reconnecting.
  http_.set_tcp_nodelay(true);
  http_.set_keep_alive_max_count(10000);
  // Announced in the Keep-Alive header; the ConnectionStream enforces it.
  http_.set_keep_alive_timeout(std::max<time_t>(
      1, std::chrono::duration_cast<std::chrono::seconds>(options_.timeouts.keep_alive).count()));
  // httplib's default also sets SO_REUSEPORT, which lets a second server share a busy port
  // silently; SO_REUSEADDR alone still allows a quick restart.
  http_.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  Router router(http_);
  add_collection_routes(router, *state_);
  add_session_routes(router, *state_);
  add_job_routes(router, *state_);
  add_coanalysis_routes(router, *state_);
  add_remix_routes(router, *state_);
  router.finish([this](const httplib::Request& req, httplib::Response& res) {
    return serve_static(state_->files, req, res);
  });
  // Rate, Host, Origin, token and body type: before routing and before the body is read.
  guard_ =
      std::make_unique<RequestGuard>(options_.host, options_.token, clients_, router.body_check());
  if (options_.port > 0) guard_->set_port(options_.port);  // bind() confirms it
  http_.set_pre_routing_handler(
      [this](const httplib::Request& req, httplib::Response& res) { return (*guard_)(req, res); });
  http_.set_expect_100_continue_handler(
      [this](const httplib::Request& req, httplib::Response& res) {
        return guard_->expect_continue(req, res);
      });
  // Errors httplib answers itself (413 over the upload limit, 400 unparsable requests) and
  // exceptions that escaped a handler also get a JSON body.
  http_.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    send_error(res, res.status,
               res.status == 413 ? "the request body is larger than " +
                                       std::to_string(k_mesh_body_limit >> 20) + " MiB"
                                 : "HTTP error " + std::to_string(res.status));
  });
  http_.set_exception_handler([](const httplib::Request&, httplib::Response& res,
                                 std::exception_ptr) { send_error(res, 500, "internal error"); });
}

ViewerServer::~ViewerServer() { stop(); }

int ViewerServer::bind() {
  if (options_.port == 0) {
    port_ = http_.bind_to_any_port(options_.host);
  } else if (http_.bind_to_port(options_.host, options_.port)) {
    port_ = options_.port;
  } else {
    port_ = -1;
  }
  if (port_ <= 0)
    throw UsageError("cannot listen on " + options_.host + ":" + std::to_string(options_.port) +
                     " (address in use or not available)");
  guard_->set_port(port_);
  return port_;
}

void ViewerServer::listen() { http_.listen_after_bind(); }

void ViewerServer::stop() {
  if (http_.is_running()) http_.stop();
}

std::string ViewerServer::origin() const {
  const std::string& h = options_.host;
  return "http://" + (h.find(':') != std::string::npos ? "[" + h + "]" : h) + ":" +
         std::to_string(port_);
}

std::string ViewerServer::url() const { return origin() + "/?token=" + options_.token; }

}  // namespace partsynth::server

#pragma once
/// httplib's server with the connection handling `partsynth serve` needs against slow and
/// greedy clients (docs/API.md "Trust model"): a fixed pool of worker threads, a per-client
/// connection limit (a client over it gets 429 at once), and every connection read and written
/// through a ConnectionStream with deadlines, so that a few slow clients cannot hold the pool.
#include <cstddef>
#include <string>

#include "server/client_limits.h"
#include "server/connection_stream.h"
#include "server/http.h"

namespace partsynth::server {

class HttpServer : public httplib::Server {
 public:
  /// `clients` must outlive the server. `threads`: the worker pool (more than
  /// clients.options().connections, so one client cannot take it all).
  HttpServer(ConnectionTimeouts timeouts, ClientLimits& clients, size_t threads);

  /// The connection whose request this thread is answering (nullptr outside a request), for
  /// a pre-routing check that refuses a request before its body is read.
  static ConnectionStream* current_connection();

  /// Answer the requests in `raw` — the bytes one client at 127.0.0.1 sends on one connection,
  /// keep-alive requests one after the other — in this process without a socket, as a
  /// connection of listen() is answered (httplib's parser, the pre-routing checks, the routes;
  /// no deadlines: every byte is already there), at most `max_requests` of them. Returns what
  /// the server writes back.
  std::string answer_in_process(const std::string& raw, size_t max_requests = 16);

 private:
  /// Replaces httplib's keep-alive loop (same protocol: up to the keep-alive count of requests
  /// per connection, each through httplib's process_request) with the deadlines above.
  bool process_and_close_socket(socket_t sock) override;

  ConnectionTimeouts timeouts_;
  ClientLimits& clients_;
};

}  // namespace partsynth::server

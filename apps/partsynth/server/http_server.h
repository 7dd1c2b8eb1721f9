#pragma once
/// httplib's server with the connection handling `partsynth serve` needs against slow and
/// greedy clients (docs/API.md "Trust model"): a fixed pool of worker threads, a per-client
/// connection limit (a client over it gets 429 at once), and every connection read and written
/// through a ConnectionStream with deadlines, so that a few slow clients cannot hold the pool.
#include <cstddef>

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

 private:
  /// Replaces httplib's keep-alive loop (same protocol: up to the keep-alive count of requests
  /// per connection, each through httplib's process_request) with the deadlines above.
  bool process_and_close_socket(socket_t sock) override;

  ConnectionTimeouts timeouts_;
  ClientLimits& clients_;
};

}  // namespace partsynth::server

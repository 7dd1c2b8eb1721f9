// Tested by tests/server/slow_clients_test.cpp (the server under slow and many clients).
#include "server/http_server.h"

#include <sys/socket.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "server/memory_stream.h"

namespace partsynth::server {
namespace {

thread_local ConnectionStream* t_current = nullptr;

/// Sets t_current for the lifetime of a connection on this worker thread.
class CurrentConnection {
 public:
  explicit CurrentConnection(ConnectionStream& s) { t_current = &s; }
  ~CurrentConnection() { t_current = nullptr; }
  CurrentConnection(const CurrentConnection&) = delete;
  CurrentConnection& operator=(const CurrentConnection&) = delete;
};

/// A complete 429 answer for a client over its connection limit, written before its request
/// is read (the JSON error of docs/API.md "Conventions").
std::string too_many_connections(int limit) {
  const std::string body = nlohmann::json{
      {"error",
       "too many connections from this address (at most " + std::to_string(limit) + " at once)"},
      {"status", 429}}.dump();
  return "HTTP/1.1 429 Too Many Requests\r\nContent-Type: application/json; charset=utf-8\r\n"
         "Content-Length: " +
         std::to_string(body.size()) + "\r\nRetry-After: 1\r\nConnection: close\r\n\r\n" + body;
}

}  // namespace

HttpServer::HttpServer(ConnectionTimeouts timeouts, ClientLimits& clients, size_t threads)
    : timeouts_(timeouts), clients_(clients) {
  new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
}

ConnectionStream* HttpServer::current_connection() { return t_current; }

std::string HttpServer::answer_in_process(const std::string& raw, size_t max_requests) {
  MemoryStream stream(raw, "127.0.0.1");
  for (size_t left = max_requests; left > 0 && !stream.at_end(); --left) {
    bool client_closes = false;
    if (!process_request(stream, /*close_connection=*/left == 1, client_closes, nullptr) ||
        client_closes)
      break;
  }
  return stream.output();
}

bool HttpServer::process_and_close_socket(socket_t sock) {
  bool ok = false;
  {
    ConnectionStream stream(sock, timeouts_, svr_sock_);
    std::string address;
    int port = -1;
    stream.get_remote_ip_and_port(address, port);
    const ClientLimits::Connection slot = clients_.open(address);
    if (!slot) {
      stream.send_all(too_many_connections(clients_.options().connections));
      stream.linger();
    } else {
      const CurrentConnection current(stream);
      for (size_t left = keep_alive_max_count_;
           left > 0 && svr_sock_ != INVALID_SOCKET && stream.wait_for_request(); --left) {
        stream.begin_request();
        bool client_closes = false;
        ok = process_request(stream, /*close_connection=*/left == 1, client_closes, nullptr);
        if (!ok || client_closes || stream.closing()) break;
      }
      if (stream.closing() && !stream.failed()) stream.linger();
    }
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace partsynth::server

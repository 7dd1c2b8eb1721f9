#pragma once
/// One client connection of `partsynth serve` as httplib reads and writes it, with deadlines
/// (docs/API.md "Trust model"): a request's line and headers must arrive within
/// `header` of its first byte and hold at most `header_bytes`; its body, and the answer, must
/// move at `min_bytes_per_second` on average after a `body_grace`; no read or write waits longer
/// than `idle` for its next byte; an idle connection is closed after `keep_alive`. A client that
/// trickles (slowloris) is cut off instead of holding a worker thread for ever.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>

#include "server/http.h"

namespace partsynth::server {

struct ConnectionTimeouts {
  std::chrono::milliseconds header{10000};      ///< request line + headers, from the first byte
  size_t header_bytes = size_t{64} << 10;       ///< request line + headers at most
  std::chrono::milliseconds idle{5000};         ///< longest wait for the next byte
  std::chrono::milliseconds keep_alive{5000};   ///< longest wait for the next request
  std::chrono::milliseconds body_grace{10000};  ///< a body or an answer gets this ...
  double min_bytes_per_second = 256.0 * 1024;   ///< ... plus its size at this rate
};

class ConnectionStream final : public httplib::Stream {
 public:
  using Clock = std::chrono::steady_clock;

  /// `listening`: the server's listening socket, INVALID_SOCKET once it stops (every wait ends
  /// then). The stream does not own `sock`.
  ConnectionStream(socket_t sock, const ConnectionTimeouts& timeouts,
                   const std::atomic<socket_t>& listening);

  /// Wait up to the keep-alive timeout for the next request's first byte; false on timeout,
  /// a closed connection or a stopping server.
  bool wait_for_request();
  /// Start a new request: its header deadline runs from now, its counters from 0.
  void begin_request();
  /// True when a read or write missed its deadline, or the headers were too long.
  bool failed() const { return failed_; }
  /// Close the connection after the current answer (a request refused before its body was
  /// read: what follows on the connection is not a request).
  void close_after_response() { close_after_response_ = true; }
  bool closing() const { return close_after_response_ || failed_; }

  /// Send `bytes` before any request was read (a refusal), within the idle timeout.
  bool send_all(std::string_view bytes);
  /// Close the sending side and discard what the client still sends (at most 2 s and 4 MiB),
  /// so that it reads the answer instead of a connection reset.
  void linger();

  // httplib::Stream
  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* ptr, size_t size) override;
  ssize_t write(const char* ptr, size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  socket_t socket() const override { return sock_; }

 private:
  /// Wait until `events` (POLLIN / POLLOUT) on the socket, at most until `deadline` and `idle`
  /// from now; false on timeout or when the server stops.
  bool wait(short events, Clock::time_point deadline, std::chrono::milliseconds idle) const;
  Clock::time_point read_deadline() const;
  Clock::time_point write_deadline() const;
  /// Count `n` bytes handed to httplib: header bytes until the blank line, then body bytes.
  void account(const char* p, size_t n);

  socket_t sock_;
  const ConnectionTimeouts& timeouts_;
  const std::atomic<socket_t>& listening_;
  char buffer_[4096];
  size_t buffer_at_ = 0, buffer_end_ = 0;
  bool in_headers_ = true;
  int crlf_state_ = 0;  ///< progress through "\r\n\r\n"
  size_t header_bytes_ = 0, body_bytes_ = 0, written_ = 0;
  bool answering_ = false;
  Clock::time_point request_start_, body_start_, answer_start_;
  bool failed_ = false;
  bool close_after_response_ = false;
};

}  // namespace partsynth::server

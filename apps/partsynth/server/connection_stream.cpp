// Tested by tests/server/slow_clients_test.cpp (slow and stalled connections time out).
#include "server/connection_stream.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace partsynth::server {
namespace {

using std::chrono::milliseconds;

/// Longest single poll, so that a stopping server ends every wait soon.
constexpr milliseconds k_poll_slice{100};

void address_of(socket_t sock, bool peer, std::string& ip, int& port) {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  const int rc = peer ? getpeername(sock, reinterpret_cast<sockaddr*>(&addr), &len)
                      : getsockname(sock, reinterpret_cast<sockaddr*>(&addr), &len);
  char host[NI_MAXHOST], serv[NI_MAXSERV];
  if (rc != 0 || getnameinfo(reinterpret_cast<sockaddr*>(&addr), len, host, sizeof host, serv,
                             sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    ip.clear();
    port = -1;
    return;
  }
  ip = host;
  port = std::atoi(serv);
}

}  // namespace

ConnectionStream::ConnectionStream(socket_t sock, const ConnectionTimeouts& timeouts,
                                   const std::atomic<socket_t>& listening)
    : sock_(sock), timeouts_(timeouts), listening_(listening) {
  begin_request();
}

bool ConnectionStream::wait(short events, Clock::time_point deadline, milliseconds idle) const {
  const auto until = std::min(deadline, Clock::now() + idle);
  for (;;) {
    if (listening_ == INVALID_SOCKET) return false;
    const auto left = std::chrono::duration_cast<milliseconds>(until - Clock::now());
    if (left.count() <= 0) return false;
    pollfd p{sock_, events, 0};
    const int rc = ::poll(&p, 1, static_cast<int>(std::min(left, k_poll_slice).count()) + 1);
    if (rc < 0 && errno != EINTR) return false;
    // Readiness, or hang-up / error, which the next recv / send reports.
    if (rc > 0) return true;
  }
}

bool ConnectionStream::wait_for_request() {
  if (buffer_at_ < buffer_end_) return true;  // a pipelined request is already here
  return wait(POLLIN, Clock::now() + timeouts_.keep_alive, timeouts_.keep_alive);
}

void ConnectionStream::begin_request() {
  in_headers_ = true;
  crlf_state_ = 0;
  header_bytes_ = body_bytes_ = written_ = 0;
  answering_ = false;
  request_start_ = Clock::now();
}

ConnectionStream::Clock::time_point ConnectionStream::read_deadline() const {
  if (in_headers_) return request_start_ + timeouts_.header;
  return body_start_ + timeouts_.body_grace +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
             static_cast<double>(body_bytes_) / timeouts_.min_bytes_per_second));
}

ConnectionStream::Clock::time_point ConnectionStream::write_deadline() const {
  const auto start = answering_ ? answer_start_ : Clock::now();
  return start + timeouts_.body_grace +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
             static_cast<double>(written_) / timeouts_.min_bytes_per_second));
}

void ConnectionStream::account(const char* p, size_t n) {
  if (!in_headers_) {
    body_bytes_ += n;
    return;
  }
  static constexpr char k_end[] = "\r\n\r\n";
  for (size_t i = 0; i < n; ++i) {
    ++header_bytes_;
    crlf_state_ = p[i] == k_end[crlf_state_] ? crlf_state_ + 1 : (p[i] == '\r' ? 1 : 0);
    if (crlf_state_ == 4) {
      in_headers_ = false;
      body_start_ = Clock::now();
      body_bytes_ = n - i - 1;
      return;
    }
  }
}

bool ConnectionStream::is_readable() const {
  return buffer_at_ < buffer_end_ || wait(POLLIN, read_deadline(), timeouts_.idle);
}

bool ConnectionStream::is_writable() const {
  return wait(POLLOUT, write_deadline(), timeouts_.idle);
}

ssize_t ConnectionStream::read(char* ptr, size_t size) {
  if (size == 0) return 0;
  if (failed_) return -1;
  if (buffer_at_ == buffer_end_) {
    for (;;) {
      if (!wait(POLLIN, read_deadline(), timeouts_.idle)) {
        failed_ = true;
        return -1;
      }
      const ssize_t n = ::recv(sock_, buffer_, sizeof buffer_, MSG_DONTWAIT);
      if (n > 0) {
        buffer_at_ = 0;
        buffer_end_ = static_cast<size_t>(n);
        break;
      }
      if (n == 0) return 0;  // the client closed
      if (errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK) return -1;
    }
  }
  const size_t n = std::min(size, buffer_end_ - buffer_at_);
  account(buffer_ + buffer_at_, n);
  if (in_headers_ && header_bytes_ > timeouts_.header_bytes) {
    failed_ = true;
    return -1;
  }
  std::memcpy(ptr, buffer_ + buffer_at_, n);
  buffer_at_ += n;
  return static_cast<ssize_t>(n);
}

ssize_t ConnectionStream::write(const char* ptr, size_t size) {
  if (failed_) return -1;
  if (!answering_) {
    answering_ = true;
    answer_start_ = Clock::now();
  }
  for (;;) {
    const ssize_t n = ::send(sock_, ptr, size, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n >= 0) {
      written_ += static_cast<size_t>(n);
      return n;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return -1;
    if (!wait(POLLOUT, write_deadline(), timeouts_.idle)) {
      failed_ = true;
      return -1;
    }
  }
}

bool ConnectionStream::send_all(std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = write(bytes.data(), bytes.size());
    if (n < 0) return false;
    bytes.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

void ConnectionStream::linger() {
  ::shutdown(sock_, SHUT_WR);
  const auto until = Clock::now() + std::chrono::seconds(2);
  size_t discarded = 0;
  char sink[16384];
  while (discarded < (size_t{4} << 20) && wait(POLLIN, until, milliseconds(2000))) {
    const ssize_t n = ::recv(sock_, sink, sizeof sink, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN && errno != EWOULDBLOCK)) break;
    if (n > 0) discarded += static_cast<size_t>(n);
  }
}

void ConnectionStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  address_of(sock_, true, ip, port);
}

void ConnectionStream::get_local_ip_and_port(std::string& ip, int& port) const {
  address_of(sock_, false, ip, port);
}

}  // namespace partsynth::server

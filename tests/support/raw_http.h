#pragma once
// A minimal HTTP/1.1 client over one TCP connection, for tests and the load driver that need
// what httplib's client does not offer: a chosen source address (127.0.0.N: many "clients" on
// one machine), bytes trickled one at a time, and timing of every answer.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <map>
#include <string>

namespace partsynth::testing {

class RawConnection {
 public:
  struct Answer {
    int status = 0;                              ///< 0: no (complete) answer
    std::map<std::string, std::string> headers;  ///< names lowercase
    std::string body;
  };

  RawConnection() = default;
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  ~RawConnection() { close(); }

  /// Connect to 127.0.0.1:port from `source` (another loopback address, "" = any).
  bool connect(int port, const std::string& source = "") {
    close();
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) return false;
    int one = 1;
    setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    if (!source.empty()) {
      sockaddr_in from{};
      from.sin_family = AF_INET;
      inet_pton(AF_INET, source.c_str(), &from.sin_addr);
      if (::bind(fd_, reinterpret_cast<sockaddr*>(&from), sizeof from) != 0) return fail();
    }
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<uint16_t>(port));
    inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&to), sizeof to) != 0) return fail();
    buffer_.clear();
    return true;
  }
  bool connected() const { return fd_ >= 0; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

  /// Send all of `bytes`; false when the connection is gone.
  bool send(const std::string& bytes) {
    size_t at = 0;
    while (at < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      at += static_cast<size_t>(n);
    }
    return true;
  }

  /// Read one answer, waiting at most `timeout` in all.
  Answer read_answer(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    Answer a;
    size_t end;
    while ((end = buffer_.find("\r\n\r\n")) == std::string::npos)
      if (!fill(until)) return a;
    const std::string head = buffer_.substr(0, end);
    buffer_.erase(0, end + 4);
    size_t line_end = head.find("\r\n");
    const std::string status_line = head.substr(0, line_end);
    if (status_line.size() < 12) return a;
    for (size_t at = line_end; at != std::string::npos && at < head.size();) {
      const size_t next = head.find("\r\n", at + 2);
      const std::string line =
          head.substr(at + 2, next == std::string::npos ? std::string::npos : next - at - 2);
      const size_t colon = line.find(':');
      if (colon != std::string::npos) {
        std::string name = line.substr(0, colon);
        for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const size_t value = line.find_first_not_of(' ', colon + 1);
        a.headers[name] = value == std::string::npos ? "" : line.substr(value);
      }
      at = next;
    }
    const size_t length = a.headers.count("content-length")
                              ? std::strtoul(a.headers["content-length"].c_str(), nullptr, 10)
                              : 0;
    while (buffer_.size() < length)
      if (!fill(until)) return a;
    a.body = buffer_.substr(0, length);
    buffer_.erase(0, length);
    a.status = std::atoi(status_line.c_str() + 9);
    if (a.headers["connection"] == "close") close();
    return a;
  }

  /// Send a request and read its answer (`extra_headers` end with "\r\n" each).
  Answer request(const std::string& method, const std::string& target, int port,
                 const std::string& extra_headers, const std::string& body,
                 std::chrono::milliseconds timeout) {
    std::string r = method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                    "\r\n" + extra_headers;
    if (!body.empty() || method == "POST" || method == "PUT")
      r += "Content-Length: " + std::to_string(body.size()) + "\r\n";
    r += "\r\n" + body;
    if (!send(r)) return {};
    return read_answer(timeout);
  }

  /// True when the server closes the connection within `timeout` (what it sends first, e.g. an
  /// error answer, is read and dropped).
  bool closed_within(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          until - std::chrono::steady_clock::now());
      if (left.count() <= 0) return false;
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
      char buf[4096];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) return true;
      buffer_.append(buf, static_cast<size_t>(n));
    }
  }

  /// What was received and not yet read as an answer.
  const std::string& received() const { return buffer_; }

 private:
  bool fail() {
    close();
    return false;
  }
  bool fill(std::chrono::steady_clock::time_point until) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    if (fd_ < 0 || left.count() <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    char buf[16384];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n <= 0) return false;
    buffer_.append(buf, static_cast<size_t>(n));
    return true;
  }

  int fd_ = -1;
  std::string buffer_;
};

}  // namespace partsynth::testing

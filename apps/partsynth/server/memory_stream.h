#pragma once
/// An httplib::Stream over bytes in memory: httplib reads a connection's requests from a string
/// and writes its answers to another, with no socket. HttpServer::answer_in_process uses it, so
/// that the whole request path of `partsynth serve` — httplib's request parser, the checks of
/// RequestGuard, routing and every handler — can be driven in-process (the request fuzzer,
/// fuzz/fuzz_server_request.cpp, and tests).
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <string>
#include <utility>

#include "server/http.h"

namespace partsynth::server {

class MemoryStream final : public httplib::Stream {
 public:
  /// `input`: what the client sends; `remote_ip`: the client address the server sees.
  MemoryStream(std::string input, std::string remote_ip)
      : input_(std::move(input)), remote_ip_(std::move(remote_ip)) {}

  /// True once every input byte was read.
  bool at_end() const { return position_ >= input_.size(); }
  /// Everything the server wrote.
  const std::string& output() const { return output_; }

  // httplib::Stream
  bool is_readable() const override { return true; }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const size_t n = std::min(size, input_.size() - position_);
    if (n > 0) std::memcpy(ptr, input_.data() + position_, n);
    position_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    output_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = remote_ip_;
    port = 0;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 0;
  }
  socket_t socket() const override { return INVALID_SOCKET; }

 private:
  std::string input_;
  size_t position_ = 0;
  std::string output_;
  std::string remote_ip_;
};

}  // namespace partsynth::server

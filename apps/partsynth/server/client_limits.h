#pragma once
/// Per-client limits of `partsynth serve` (docs/API.md "Trust model"), keyed by the remote
/// address: how many connections one client may hold open at once, and how many requests it may
/// send (a token bucket: `burst` at once, `requests_per_second` sustained). A client over either
/// is answered 429, so that no one client can take every worker thread or the CPU.
#include <chrono>
#include <mutex>
#include <string>
#include <unordered_map>

namespace partsynth::server {

struct ClientLimitOptions {
  int connections = 16;              ///< open connections per client address
  double requests_per_second = 300;  ///< sustained request rate per client address
  double burst = 1000;               ///< requests a client may send at once (bucket size)
};

class ClientLimits {
 public:
  explicit ClientLimits(ClientLimitOptions options) : options_(options) {}
  ClientLimits(const ClientLimits&) = delete;
  ClientLimits& operator=(const ClientLimits&) = delete;

  /// One open connection of a client, counted while the object lives (empty: refused).
  class Connection {
   public:
    Connection() = default;
    Connection(Connection&& o) noexcept : owner_(o.owner_), address_(std::move(o.address_)) {
      o.owner_ = nullptr;
    }
    Connection& operator=(Connection&&) = delete;
    ~Connection();
    explicit operator bool() const { return owner_ != nullptr; }

   private:
    friend class ClientLimits;
    Connection(ClientLimits* owner, std::string address)
        : owner_(owner), address_(std::move(address)) {}
    ClientLimits* owner_ = nullptr;
    std::string address_;
  };

  /// Count a new connection from `address`; an empty Connection when the client already holds
  /// options.connections of them.
  Connection open(const std::string& address);

  /// Take one request from `address`'s bucket; false when it is empty (the client is over its
  /// rate).
  bool take_request(const std::string& address);

  const ClientLimitOptions& options() const { return options_; }

 private:
  struct Bucket {
    double tokens;
    std::chrono::steady_clock::time_point last;
  };
  void close(const std::string& address);

  ClientLimitOptions options_;
  std::mutex mutex_;
  std::unordered_map<std::string, int> open_;        ///< open connections per address
  std::unordered_map<std::string, Bucket> buckets_;  ///< request buckets per address
};

}  // namespace partsynth::server

// Tested by tests/server/slow_clients_test.cpp (per-client limits (429, Retry-After)).
#include "server/client_limits.h"

#include <algorithm>

namespace partsynth::server {

/// Buckets kept before full (idle) ones are forgotten: a bounded map whatever the addresses.
constexpr size_t k_max_buckets = 4096;

ClientLimits::Connection::~Connection() {
  if (owner_) owner_->close(address_);
}

ClientLimits::Connection ClientLimits::open(const std::string& address) {
  std::lock_guard<std::mutex> lock(mutex_);
  int& n = open_[address];
  if (n >= options_.connections) {
    if (n == 0) open_.erase(address);
    return {};
  }
  ++n;
  return Connection(this, address);
}

void ClientLimits::close(const std::string& address) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = open_.find(address);
  if (it != open_.end() && --it->second <= 0) open_.erase(it);
}

bool ClientLimits::take_request(const std::string& address) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  auto refill = [&](Bucket& b) {
    const double seconds = std::chrono::duration<double>(now - b.last).count();
    b.tokens = std::min(options_.burst, b.tokens + seconds * options_.requests_per_second);
    b.last = now;
  };
  if (buckets_.size() >= k_max_buckets && !buckets_.count(address)) {
    for (auto it = buckets_.begin(); it != buckets_.end();) {
      refill(it->second);
      it = it->second.tokens >= options_.burst ? buckets_.erase(it) : std::next(it);
    }
  }
  auto [it, added] = buckets_.try_emplace(address, Bucket{options_.burst, now});
  Bucket& b = it->second;
  if (!added) refill(b);
  if (b.tokens < 1.0) return false;
  b.tokens -= 1.0;
  return true;
}

}  // namespace partsynth::server

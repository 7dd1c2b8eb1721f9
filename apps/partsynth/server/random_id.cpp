// Tested by tests/server/session_api_test.cpp (session ids created and resumed; their randomness is
// not tested).
#include "server/random_id.h"

#include <cstdio>
#include <mutex>
#include <random>

namespace partsynth::server {

std::string random_hex_id() {
  static std::mutex m;
  static std::random_device rd;
  std::lock_guard<std::mutex> lock(m);
  std::string id;
  for (int i = 0; i < 4; ++i) {
    char buf[9];
    std::snprintf(buf, sizeof buf, "%08x", static_cast<unsigned>(rd()));
    id += buf;
  }
  return id;
}

}  // namespace partsynth::server

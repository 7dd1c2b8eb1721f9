// Tested by tests/store/database_test.cpp (content hashes that change with the geometry and only
// then).
#include "partsynth/core/content_hash.h"

#include <cstdio>

namespace partsynth {

Hasher& Hasher::bytes(const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h_ ^= p[i];
    h_ *= 1099511628211ull;
  }
  return *this;
}

Hasher& Hasher::str(std::string_view s) {
  i64(static_cast<int64_t>(s.size()));
  return bytes(s.data(), s.size());
}

std::string Hasher::hex() const { return to_hex(h_); }

std::string to_hex(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

uint64_t shape_content_hash(const Shape& s) {
  Hasher h;
  h.i64(s.mesh.V.rows()).i64(s.mesh.F.rows());
  h.bytes(s.mesh.V.data(), sizeof(double) * s.mesh.V.size());
  h.bytes(s.mesh.F.data(), sizeof(int) * s.mesh.F.size());
  h.i64(s.labels.size()).bytes(s.labels.data(), sizeof(int) * s.labels.size());
  h.i64(s.components.size()).bytes(s.components.data(), sizeof(int) * s.components.size());
  return h.value();
}

}  // namespace partsynth

#pragma once
/// Stable 64-bit content hashes (FNV-1a) of meshes, labels and settings, used as cache keys.
#include <cstdint>
#include <string>
#include <string_view>

#include "partsynth/core/shape.h"

namespace partsynth {

/// Incremental FNV-1a 64-bit hash; identical input bytes give identical hashes on every platform
/// with IEEE doubles and little-endian ints (what the store assumes).
class Hasher {
 public:
  Hasher& bytes(const void* data, size_t n);
  Hasher& str(std::string_view s);
  Hasher& i64(int64_t v) { return bytes(&v, sizeof v); }
  Hasher& f64(double v) { return bytes(&v, sizeof v); }
  uint64_t value() const { return h_; }
  /// 16 lowercase hex digits.
  std::string hex() const;

 private:
  uint64_t h_ = 1469598103934665603ull;
};

/// Hash of a shape's geometry, labels and components (not its name or path).
uint64_t shape_content_hash(const Shape& shape);

/// 16 lowercase hex digits of h.
std::string to_hex(uint64_t h);

}  // namespace partsynth

#pragma once
/// Appending numbers to a byte string in little-endian order (PLY binary_little_endian, GLB).
#include <bit>
#include <cstring>
#include <string>
#include <utility>

namespace partsynth {

/// Append the bytes of v to out, least significant first, on any host.
template <class T>
void put_le(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

}  // namespace partsynth

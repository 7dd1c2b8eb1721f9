#pragma once
/// Byte order of stored numbers, on any host: reading values stored little- or big-endian (STL,
/// PLY, GLB), appending little-endian values (PLY, GLB, the server's mesh format) and converting
/// whole arrays in place (the database's blobs).
#include <bit>
#include <cstddef>
#include <cstring>
#include <string>
#include <utility>

namespace partsynth {

static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "mixed-endian hosts are not supported");

/// The value of the sizeof(T) bytes at `p`, stored in byte order `order`.
template <class T>
T load_bytes(const unsigned char* p, std::endian order) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (order != std::endian::native)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

/// The value of the sizeof(T) bytes at `p`, stored least significant first.
template <class T>
T load_le(const unsigned char* p) {
  return load_bytes<T>(p, std::endian::little);
}

/// Append the bytes of v to out, least significant first.
template <class T>
void put_le(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

/// Turn `n_bytes` of `width`-byte values between host order and little-endian, in place (a no-op
/// on a little-endian host; the same call converts both ways).
inline void swap_to_little_endian(char* buf, size_t n_bytes, size_t width) {
  if constexpr (std::endian::native == std::endian::big)
    for (size_t at = 0; at + width <= n_bytes; at += width)
      for (size_t i = 0; i < width / 2; ++i) std::swap(buf[at + i], buf[at + width - 1 - i]);
}

}  // namespace partsynth

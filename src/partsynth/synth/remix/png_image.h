#pragma once
/// A small RGB image and its PNG encoding (ISO/IEC 15948), for the remix contact sheet's
/// thumbnails: zlib stream of stored (uncompressed) deflate blocks, so no compression library is
/// needed; a 160 × 160 thumbnail is 77 kB.
#include <cstdint>
#include <string>
#include <vector>

namespace partsynth {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< row-major, 3 bytes per pixel, top row first
  RgbImage() = default;
  RgbImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b);
};

/// The bytes of a PNG file (8-bit RGB, no interlace, filter 0 on every row).
std::string encode_png(const RgbImage& image);

}  // namespace partsynth

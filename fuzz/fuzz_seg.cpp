// libFuzzer target: the .seg reader (parse_seg), with and without an expected face count.
#include "fuzz_target.h"
#include "partsynth/io/seg_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The first byte, when odd, asks for a face count taken from the next four bytes (a mesh of
  // any size, up to 2^31 - 1 faces); the rest is the file.
  int expected = -1;
  if (size >= 5 && (data[0] & 1)) {
    expected = static_cast<int>((uint32_t(data[1]) | uint32_t(data[2]) << 8 |
                                 uint32_t(data[3]) << 16 | uint32_t(data[4] & 0x7F) << 24));
    data += 5;
    size -= 5;
  }
  return partsynth::fuzz::run_one(
      [&] { partsynth::parse_seg(partsynth::fuzz::as_text(data, size), "fuzz.seg", expected); });
}

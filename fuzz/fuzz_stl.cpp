// libFuzzer target: the STL reader (parse_stl: ASCII and binary).
#include "fuzz_target.h"
#include "partsynth/io/stl_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one(
      [&] { partsynth::parse_stl(partsynth::fuzz::as_text(data, size), "fuzz.stl"); });
}

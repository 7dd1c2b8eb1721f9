// libFuzzer target: the OFF reader (parse_off).
#include "fuzz_target.h"
#include "partsynth/io/off_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one(
      [&] { partsynth::parse_off(partsynth::fuzz::as_text(data, size), "fuzz.off"); });
}

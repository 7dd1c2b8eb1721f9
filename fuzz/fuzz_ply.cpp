// libFuzzer target: the PLY reader (parse_ply: ascii and both binary byte orders).
#include "fuzz_target.h"
#include "partsynth/io/ply_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one(
      [&] { partsynth::parse_ply(partsynth::fuzz::as_text(data, size), "fuzz.ply"); });
}

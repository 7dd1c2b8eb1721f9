// libFuzzer target: synthesis scripts (parse_script: JSON and every step's schema).
#include "fuzz_target.h"
#include "partsynth/synth/synth_script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one([&] {
    partsynth::parse_script(std::string(partsynth::fuzz::as_text(data, size)), "fuzz.json");
  });
}

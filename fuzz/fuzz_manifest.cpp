// libFuzzer target: the collection manifest (parse_manifest; reads no file).
#include "fuzz_target.h"
#include "partsynth/io/collection_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one([&] {
    partsynth::parse_manifest(partsynth::fuzz::as_text(data, size), "/fuzz/manifest.json");
  });
}

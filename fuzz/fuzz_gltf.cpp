// libFuzzer target: the glTF reader (parse_gltf: .gltf text and GLB, through tinygltf).
#include "fuzz_target.h"
#include "partsynth/io/gltf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one(
      [&] { partsynth::parse_gltf(partsynth::fuzz::as_text(data, size), "fuzz.glb"); });
}

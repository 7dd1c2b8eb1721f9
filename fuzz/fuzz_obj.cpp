// libFuzzer target: the OBJ reader (parse_obj: pre-scan, tinyobjloader, partsynth conventions).
#include "fuzz_target.h"
#include "partsynth/io/obj_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one(
      [&] { partsynth::parse_obj(std::string(partsynth::fuzz::as_text(data, size)), "fuzz.obj"); });
}

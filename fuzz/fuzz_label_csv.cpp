// libFuzzer target: the label-name CSV reader (parse_label_csv).
#include "fuzz_target.h"
#include "partsynth/io/label_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return partsynth::fuzz::run_one(
      [&] { partsynth::parse_label_csv(partsynth::fuzz::as_text(data, size), "fuzz.csv"); });
}

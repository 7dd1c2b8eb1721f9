// libFuzzer start-up shared by every target: readers warn about skipped data, and a fuzzer would
// print millions of such lines.
#include <string>

#include "partsynth/core/log.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  partsynth::set_warning_sink([](const std::string&) {});
  return 0;
}

#pragma once
// The shared body of every libFuzzer target: the reader either accepts the bytes or refuses them
// with partsynth's error for bad input. Any other exception, a crash, a sanitizer report, a hang
// or an allocation beyond libFuzzer's limits is a bug that the run reports. Every target links
// fuzz_init.cpp (warnings silenced) and defines LLVMFuzzerTestOneInput with run_one.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "partsynth/core/error.h"

namespace partsynth::fuzz {

/// The input as text (the readers take bytes in a string).
inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Run `read` on one input; InputError (and UsageError, for scripts) are the expected refusals.
template <class Read>
int run_one(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const UsageError&) {
  }
  return 0;
}

}  // namespace partsynth::fuzz

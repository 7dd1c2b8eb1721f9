#pragma once
/// The floating-point environment held for the lifetime of an object (C's feholdexcept): inside
/// it no floating-point trap fires, and on leaving it the environment — trap mask and exception
/// flags — is restored as it was, so nothing raised inside is left behind. For code that raises
/// FP exceptions by design on its way to a correct result, such as strtod on an out-of-range
/// number before the JSON parser refuses it (core/bounded_json.cpp). Debug test runs trap FP
/// exceptions everywhere else (tests/support/fp_traps.cpp, CONVENTIONS.md item 8). The hold is
/// per thread: work handed to other threads is not covered.
#include <cfenv>

namespace partsynth {

class HeldFpEnvironment {
 public:
  HeldFpEnvironment() { feholdexcept(&saved_); }
  ~HeldFpEnvironment() { fesetenv(&saved_); }
  HeldFpEnvironment(const HeldFpEnvironment&) = delete;
  HeldFpEnvironment& operator=(const HeldFpEnvironment&) = delete;

 private:
  std::fenv_t saved_;
};

}  // namespace partsynth

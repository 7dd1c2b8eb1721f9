// Every test program of a debug build (the sanitizer pass, `make sanitize`) traps floating-point
// errors — division by zero, invalid operations, overflow — so that a 0/0 hidden in a degenerate
// case fails loudly (SIGFPE at the operation) instead of propagating NaN (CONVENTIONS.md, item
// 8). Release runs leave the FP environment alone. Threads started afterwards (TBB's workers)
// inherit the trap mask; tests/geometry/fp_traps_test.cpp checks it is on.
// Two rules follow for the library: a check for non-finite values must not itself raise one —
// Eigen's allFinite() computes x − x, which traps on the very infinity it looks for, so the
// library writes .array().isFinite().all() (std::isfinite); and where hostile input may overflow
// by design (strtod on "1e999" before the parser refuses it), the FP environment is held
// (feholdexcept, core/bounded_json.cpp).
#include <cfenv>

#include <gtest/gtest.h>

namespace {

class FpTrapEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
#if !defined(NDEBUG) && defined(__GLIBC__)
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
#endif
  }
};

[[maybe_unused]] ::testing::Environment* const fp_trap_env =
    ::testing::AddGlobalTestEnvironment(new FpTrapEnvironment);

}  // namespace

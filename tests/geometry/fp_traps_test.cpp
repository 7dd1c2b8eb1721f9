// The floating-point traps of debug test runs (tests/support/fp_traps.cpp, linked into every
// test program) are on: division by zero, invalid operations and overflow trap, on the main
// thread and on TBB's worker threads. Release runs (`make test`) skip this test; the sanitizer
// pass (`make sanitize`, a debug build; not yet in CI) runs it.
#include <sys/wait.h>

#include <cfenv>
#include <cstdlib>
#include <thread>

#include <gtest/gtest.h>

namespace {

[[maybe_unused]] constexpr int k_trapped = FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW;

/// The child did not finish normally: killed by SIGFPE, or (under AddressSanitizer, which
/// catches SIGFPE to report it) aborted with a report.
[[maybe_unused]] bool did_not_finish(int status) {
  return !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

}  // namespace

TEST(FpTraps, EnabledInDebugBuilds) {
#if !defined(NDEBUG) && defined(__GLIBC__)
  EXPECT_EQ(fegetexcept() & k_trapped, k_trapped);
  int in_thread = 0;
  std::thread([&] { in_thread = fegetexcept(); }).join();
  EXPECT_EQ(in_thread & k_trapped, k_trapped) << "a new thread inherits the trap mask";
#else
  GTEST_SKIP() << "floating-point traps are only enabled in debug builds (make sanitize)";
#endif
}

TEST(FpTraps, DivisionByZeroTrapsInDebugBuilds) {
#if !defined(NDEBUG) && defined(__GLIBC__)
  EXPECT_EXIT(
      {
        volatile double zero = 0.0;
        volatile double one = 1.0;
        volatile double r = one / zero;
        (void)r;
        std::_Exit(0);
      },
      did_not_finish, "");
#else
  GTEST_SKIP() << "floating-point traps are only enabled in debug builds (make sanitize)";
#endif
}

// Debug test runs of the geometry suite trap floating-point errors (division by zero, invalid
// operations, overflow), so a 0/0 hidden in a degenerate case fails loudly instead of
// propagating NaN (CONVENTIONS.md, item 8). Release runs leave the FP environment alone.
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

TEST(FpTraps, EnabledInDebugBuilds) {
#if !defined(NDEBUG) && defined(__GLIBC__)
  EXPECT_NE(fegetexcept() & FE_DIVBYZERO, 0);
#else
  GTEST_SKIP() << "floating-point traps are only enabled in debug builds";
#endif
}

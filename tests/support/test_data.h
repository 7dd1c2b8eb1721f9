#pragma once
// Locating real datasets and scratch folders from tests.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace partsynth::testing {

/// Folder holding the real datasets (../shared/datasets), from $PARTSYNTH_DATASETS or the build
/// default.
inline std::filesystem::path datasets_dir() {
  if (const char* env = std::getenv("PARTSYNTH_DATASETS")) return env;
  return PARTSYNTH_DATASETS_DEFAULT;
}

/// A fresh, empty scratch folder under the build tree, unique per test.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path p = std::filesystem::path(PARTSYNTH_BINARY_DIR) / "test-scratch" /
                            (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace partsynth::testing

/// Skip the current test with a clear message when a dataset path is missing.
#define PARTSYNTH_REQUIRE_DATASET(path)                                                        \
  do {                                                                                         \
    if (!std::filesystem::exists(path))                                                        \
      GTEST_SKIP() << "dataset not found at " << (path)                                        \
                   << " (expected ../shared/datasets; set PARTSYNTH_DATASETS to point at it)"; \
  } while (0)

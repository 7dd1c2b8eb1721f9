#include "partsynth/io/file_bytes.h"

#include <gtest/gtest.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

TEST(FileBytes, ReadsWholeFileIncludingNulBytes) {
  auto dir = testing::scratch_dir();
  std::string content("a\0b\nc", 5);
  auto p = testing::write_file(dir, "f.bin", content);
  EXPECT_EQ(read_file_bytes(p), content);
  EXPECT_EQ(read_file_bytes(testing::write_file(dir, "empty", "")), "");
}

TEST(FileBytes, MissingFile) {
  auto dir = testing::scratch_dir();
  testing::expect_input_error([&] { read_file_bytes(dir / "missing.off"); }, "missing.off", "",
                              "cannot open file: No such file or directory");
}

TEST(FileBytes, FolderIsNotAFile) {
  auto dir = testing::scratch_dir();
  testing::expect_input_error([&] { read_file_bytes(dir); }, dir.filename().string(), "",
                              "cannot open file: Is a directory");
}

}  // namespace
}  // namespace partsynth

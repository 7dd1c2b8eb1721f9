#include "partsynth/io/atomic_write.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io_test_util.h"

namespace partsynth {
namespace {

using testing::list_dir;
using testing::scratch_dir;
using testing::slurp;

TEST(AtomicWrite, WritesAndReplaces) {
  auto dir = scratch_dir();
  auto p = dir / "out.txt";
  write_file_atomically(p, "first");
  EXPECT_EQ(slurp(p), "first");
  write_file_atomically(p, "second, longer");
  EXPECT_EQ(slurp(p), "second, longer");
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"out.txt"});
}

TEST(AtomicWrite, AbandonedWriteLeavesNoFile) {
  auto dir = scratch_dir();
  auto p = dir / "out.bin";
  try {
    AtomicFile f(p);
    f.write("partial data");
    EXPECT_TRUE(std::filesystem::exists(f.temp_path()));
    throw std::runtime_error("writer failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(std::filesystem::exists(p));
  EXPECT_TRUE(list_dir(dir).empty()) << "temporary file left behind";
}

TEST(AtomicWrite, AbandonedWriteKeepsOldFile) {
  auto dir = scratch_dir();
  auto p = dir / "out.bin";
  write_file_atomically(p, "old content");
  {
    AtomicFile f(p);
    f.write("new");
  }  // no commit
  EXPECT_EQ(slurp(p), "old content");
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"out.bin"});
}

TEST(AtomicWrite, MissingFolderIsInputError) {
  auto dir = scratch_dir();
  auto p = dir / "no" / "such" / "out.txt";
  testing::expect_input_error([&] { write_file_atomically(p, "x"); }, "out.txt", "",
                              "cannot write file: No such file or directory");
}

TEST(AtomicWrite, ParentIsAFileIsInputError) {
  auto dir = scratch_dir();
  testing::write_file(dir, "plain.txt", "x");
  testing::expect_input_error([&] { write_file_atomically(dir / "plain.txt" / "out.obj", "x"); },
                              "out.obj", "", "cannot write file: Not a directory");
  EXPECT_EQ(list_dir(dir), std::vector<std::string>{"plain.txt"});
}

TEST(AtomicWrite, ReadOnlyFolderIsInputError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores folder permissions";
  auto dir = scratch_dir();
  std::filesystem::create_directories(dir / "ro");
  ::chmod((dir / "ro").c_str(), 0555);
  testing::expect_input_error([&] { write_file_atomically(dir / "ro" / "x.txt", "x"); }, "x.txt",
                              "", "cannot write file: Permission denied");
  ::chmod((dir / "ro").c_str(), 0755);
}

}  // namespace
}  // namespace partsynth

// import_collection_file: an import is all or nothing — a new database appears only complete, an
// existing one changes in one transaction — on errors and under SIGKILL at any moment.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "child_process.h"
#include "partsynth/core/error.h"
#include "partsynth/store/import_collection.h"
#include "store_test_shapes.h"
#include "test_data.h"

using namespace partsynth;
using namespace partsynth::store_testing;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

using FileClock = std::chrono::steady_clock;

/// Files in `dir` whose name starts with '.' (the importer's temporary files).
std::vector<std::string> hidden_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') out.push_back(e.path().filename().string());
  return out;
}

/// Fork a child that runs import_collection_file(file, c) and SIGKILL it `delay` seconds after
/// it starts. False (after a test failure) when the child could not run or failed on its own.
bool import_file_and_kill(const fs::path& file, const Collection& c, double delay) {
  const pid_t pid = fork();
  if (pid < 0) {
    ADD_FAILURE() << "fork failed";
    return false;
  }
  if (pid == 0) {
    int code = 0;
    try {
      import_collection_file(file, c);
    } catch (...) {
      code = 2;
    }
    _exit(code);
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(delay));
  return kill_and_reap(pid);
}

TEST(ImportCollectionFile, NewDatabaseAppearsOnlyWhenComplete) {
  const auto dir = partsynth::testing::scratch_dir();
  const Collection c = box_collection(200, 13);
  double full = 0;
  {
    const auto t0 = FileClock::now();
    const ImportReport r = import_collection_file(dir / "reference.psdb", c);
    full = std::chrono::duration<double>(FileClock::now() - t0).count();
    EXPECT_EQ(r.written, 200);
    EXPECT_TRUE(hidden_files(dir).empty()) << hidden_files(dir)[0];
  }
  int absent = 0, complete = 0, interrupted = 0;
  for (int k = 0; k < 8; ++k) {
    SCOPED_TRACE("kill " + std::to_string(k));
    const auto file = dir / ("kill-" + std::to_string(k) + ".psdb");
    ASSERT_TRUE(import_file_and_kill(file, c, full * (k + 0.5) / 8));
    // The child's temporary database left behind shows the kill landed inside the import.
    const auto left = hidden_files(dir);
    interrupted += !left.empty();
    for (const std::string& name : left) fs::remove(dir / name);
    if (!fs::exists(file)) {
      ++absent;  // with batches committed one by one, a kill here left the first batches
      continue;
    }
    ++complete;
    EXPECT_EQ(raw_sql(file.string(), "PRAGMA integrity_check"), "ok");
    EXPECT_EQ(Database::open(file).list_shapes().size(), 200u);
  }
  std::printf("8 kills: %d left no database (%d inside the import), %d a complete one\n", absent,
              interrupted, complete);
  EXPECT_GE(interrupted, 1) << "no kill landed during the import";
}

TEST(ImportCollectionFile, ExistingDatabaseKeepsItsStateWhenKilled) {
  const auto dir = partsynth::testing::scratch_dir();
  Collection first = box_collection(10, 4);
  Collection more = box_collection(200, 13);
  for (Shape& s : more.shapes) s.name = "more_" + s.name;
  double full = 0;
  {
    import_collection_file(dir / "reference.psdb", first);
    const auto t0 = FileClock::now();
    import_collection_file(dir / "reference.psdb", more);
    full = std::chrono::duration<double>(FileClock::now() - t0).count();
  }
  int unchanged = 0;
  for (int k = 0; k < 6; ++k) {
    SCOPED_TRACE("kill " + std::to_string(k));
    const auto file = dir / ("grow-" + std::to_string(k) + ".psdb");
    import_collection_file(file, first);
    ASSERT_TRUE(import_file_and_kill(file, more, full * (k + 0.5) / 6));
    // Frames in the WAL that no commit covers: the kill landed inside the transaction.
    std::error_code ec;
    const auto wal = fs::file_size(file.string() + "-wal", ec);
    EXPECT_EQ(raw_sql(file.string(), "PRAGMA integrity_check"), "ok");
    const size_t n = Database::open(file).list_shapes().size();
    EXPECT_TRUE(n == 10 || n == 210) << n << " shapes: a partial import";
    unchanged += n == 10 && !ec && wal > 0;
  }
  EXPECT_GE(unchanged, 1) << "no kill landed inside the import's transaction";
}

TEST(ImportCollectionFile, ErrorsLeaveNoDatabaseOrTheOldOne) {
  const auto dir = partsynth::testing::scratch_dir();
  Collection c = box_collection(40, 2);
  c.shapes.back().labels[0] = 99;  // in the third batch
  EXPECT_THROW(import_collection_file(dir / "new.psdb", c), InputError);
  EXPECT_FALSE(fs::exists(dir / "new.psdb"));
  EXPECT_TRUE(hidden_files(dir).empty());

  Collection ok = box_collection(3, 2);
  for (Shape& s : ok.shapes) s.name = "ok_" + s.name;
  import_collection_file(dir / "old.psdb", ok);
  EXPECT_THROW(import_collection_file(dir / "old.psdb", c), InputError);
  EXPECT_EQ(Database::open(dir / "old.psdb").list_shapes().size(), 3u);

  EXPECT_THROW(import_collection_file(dir / "missing" / "x.psdb", ok), StoreError);
}

TEST(ImportCollectionFile, ShapeNamesWithNulOrBidiOverridesAreRefused) {
  const auto dir = partsynth::testing::scratch_dir();
  for (const std::string& bad : {std::string("chair\0one", 9), std::string("chair\xE2\x80\xAEgpj"),
                                 std::string("chair\xFF")}) {
    Collection c;
    c.labels = numbered_labels(2);
    c.shapes = {tiny_shape("fine"), tiny_shape(bad)};
    try {
      import_collection_file(dir / "names.psdb", c);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.element(), "shape 1");
      EXPECT_THAT(e.problem(), HasSubstr("shape name 'chair"));
    }
    EXPECT_FALSE(fs::exists(dir / "names.psdb"));
  }
  Collection c;
  c.labels.add("se\x01t");
  c.labels.add("back");
  c.shapes = {tiny_shape("fine")};
  try {
    import_collection_file(dir / "names.psdb", c);
    ADD_FAILURE() << "accepted a label name with U+0001";
  } catch (const InputError& e) {
    EXPECT_EQ(e.element(), "label 0");
    EXPECT_THAT(e.problem(), HasSubstr("control character U+0001"));
  }
}

}  // namespace

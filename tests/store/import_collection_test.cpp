#include "partsynth/store/import_collection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "child_process.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"
#include "store_test_shapes.h"
#include "test_data.h"

using namespace partsynth;
using namespace partsynth::store_testing;
using ::testing::HasSubstr;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Check that every stored shape loads, matches its row and the collection's shape, and that
/// the stored shapes are the first whole batches of `c` (batches are atomic). Returns the count.
int check_consistent(const std::filesystem::path& file, const Collection& c) {
  EXPECT_EQ(raw_sql(file.string(), "PRAGMA integrity_check"), "ok");
  Database db = Database::open(file);
  const auto rows = db.list_shapes();
  const int n = static_cast<int>(rows.size());
  EXPECT_TRUE(n % k_import_batch_size == 0 || n == static_cast<int>(c.shapes.size()))
      << n << " shapes stored: not a whole number of batches";
  if (n > 0) {
    EXPECT_EQ(db.labels().names, c.labels.names);  // written with the first batch
  } else {
    EXPECT_EQ(db.labels().size(), 0);  // labels and the first batch commit together
  }
  for (int i = 0; i < n && i < static_cast<int>(c.shapes.size()); ++i) {
    EXPECT_EQ(rows[i].name, c.shapes[i].name);
    const Shape s = db.load_shape(rows[i].name);  // validates blob sizes and the content hash
    EXPECT_EQ(to_hex(shape_content_hash(s)), rows[i].content_hash);
    EXPECT_EQ(rows[i].content_hash, to_hex(shape_content_hash(c.shapes[i])));
  }
  return n;
}

}  // namespace

TEST(ImportCollection, WritesThenSkipsUnchangedShapes) {
  const auto file = partsynth::testing::scratch_dir() / "c.psdb";
  Collection c = box_collection(40, 2);
  Database db = Database::create_or_open(file);
  Progress progress("import", 40);
  ImportReport r = import_collection(db, c, &progress);
  EXPECT_EQ(r.written, 40);
  EXPECT_EQ(r.skipped, 0);
  EXPECT_EQ(db.meta("family"), "boxes");
  r = import_collection(db, c);
  EXPECT_EQ(r.written, 0);
  EXPECT_EQ(r.skipped, 40);
  c.shapes[7].labels[0] = 3;
  r = import_collection(db, c);
  EXPECT_EQ(r.written, 1);
  EXPECT_EQ(r.skipped, 39);
  const Collection back = db.load_collection();
  ASSERT_EQ(back.shapes.size(), 40u);
  EXPECT_EQ(back.shapes[7].labels, c.shapes[7].labels);
  EXPECT_EQ(back.shapes[39].name, "box039");
}

TEST(ImportCollection, MergesLabelsByNameAndReindexesShapes) {
  Database db = Database::create_or_open(partsynth::testing::scratch_dir() / "c.psdb");
  LabelSet stored;
  stored.names = {"seat", "back"};
  stored.colors = {Color{0.1f, 0.1f, 0.1f}, Color{0.2f, 0.2f, 0.2f}};
  db.put_labels(stored);

  Collection c;
  c.labels.names = {"leg", "seat"};
  c.labels.colors = {Color{0.9f, 0.9f, 0.9f}, Color{0.5f, 0.5f, 0.5f}};
  Shape s = tiny_shape();
  s.labels << 0, 1;  // leg, seat
  Shape u = tiny_shape("unlabeled");
  u.labels << -1, 1;
  c.shapes = {s, u};
  ImportReport r = import_collection(db, c);
  EXPECT_EQ(r.written, 2);

  const LabelSet merged = db.labels();
  EXPECT_EQ(merged.names, (std::vector<std::string>{"seat", "back", "leg"}));
  EXPECT_EQ(merged.colors[0], stored.colors[0]);    // existing label unchanged
  EXPECT_EQ(merged.colors[2], c.labels.colors[0]);  // new label keeps its color
  Eigen::VectorXi expect(2);
  expect << 2, 0;
  EXPECT_EQ(db.load_shape("tiny").labels, expect);
  expect << -1, 0;
  EXPECT_EQ(db.load_shape("unlabeled").labels, expect);

  // Importing the same collection again changes nothing.
  r = import_collection(db, c);
  EXPECT_EQ(r.skipped, 2);
  EXPECT_EQ(db.labels().names, merged.names);
}

TEST(ImportCollection, RejectsBadCollections) {
  Database db = Database::create_or_open(partsynth::testing::scratch_dir() / "c.psdb");
  Collection c;
  c.labels = numbered_labels(2);
  c.shapes = {tiny_shape("a"), tiny_shape("a")};
  EXPECT_THROW(import_collection(db, c), UsageError);
  c.shapes = {tiny_shape("a")};
  c.shapes[0].labels[0] = 5;
  try {
    import_collection(db, c);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("label 5 out of range"));
  }
  EXPECT_TRUE(db.list_shapes().empty());
  EXPECT_EQ(db.labels().size(), 0);  // the failed first transaction also undid the labels
}

namespace {

/// Fork a child that opens `file` and imports `c`; SIGKILL it once `at_count` shapes are visible
/// (when > 0) or `delay` seconds after it starts importing. Returns false (after a test failure)
/// when the child could not be run or failed on its own.
bool import_and_kill(const std::filesystem::path& file, const Collection& c, int at_count,
                     double delay) {
  { Database::create_or_open(file); }  // exists (and is closed) before the fork
  int ready[2];
  if (pipe(ready) != 0) {
    ADD_FAILURE() << "pipe failed";
    return false;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    ADD_FAILURE() << "fork failed";
    return false;
  }
  if (pid == 0) {
    close(ready[0]);
    int code = 0;
    try {
      Database db = Database::open(file);
      const char go = 'g';
      if (write(ready[1], &go, 1) != 1) _exit(3);
      import_collection(db, c);
    } catch (...) {
      code = 2;
    }
    _exit(code);  // no gtest or static destructors in the child
  }
  close(ready[1]);
  char go = 0;
  const bool started = read(ready[0], &go, 1) == 1;
  close(ready[0]);
  const auto t0 = Clock::now();
  if (started && at_count > 0) {
    Database poll = Database::open(file);
    while (static_cast<int>(poll.list_shapes().size()) < at_count && seconds_since(t0) < 20)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
  } else if (started) {
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
  }
  return kill_and_reap(pid);
}

}  // namespace

// A child process imports 200 shapes and is SIGKILLed part way, at several moments; the database
// must open, pass integrity_check, hold whole batches of intact shapes, and a re-run must write
// exactly the missing ones.
TEST(ImportCollection, SurvivesSigkillAtAnyMoment) {
  const auto dir = partsynth::testing::scratch_dir();
  const int n_shapes = 200;
  const Collection c = box_collection(n_shapes, 13);  // 2028 faces each
  ASSERT_EQ(c.shapes[0].num_faces(), 2028);

  // Time an uninterrupted import to place the time-based kills.
  double full = 0;
  {
    Database db = Database::create_or_open(dir / "reference.psdb");
    const auto t0 = Clock::now();
    import_collection(db, c);
    full = seconds_since(t0);
  }
  std::printf("uninterrupted import of %d shapes: %.3f s\n", n_shapes, full);

  struct Moment {
    const char* what;
    int at_count;        // kill once this many shapes are visible (-1: use at_fraction)
    double at_fraction;  // kill this fraction of `full` after the child starts importing
  };
  const Moment moments[] = {{"after the first batch", 1, 0},
                            {"at 30% of the time", -1, 0.3},
                            {"at 70% of the time", -1, 0.7},
                            {"after 150 shapes", 150, 0}};
  int interrupted = 0;
  for (const Moment& m : moments) {
    SCOPED_TRACE(m.what);
    const auto file = dir / (std::string("kill-") + std::to_string(&m - moments) + ".psdb");
    ASSERT_TRUE(import_and_kill(file, c, m.at_count, m.at_fraction * full));
    const int present = check_consistent(file, c);
    std::printf("killed %-22s: %3d of %d shapes stored\n", m.what, present, n_shapes);
    if (present > 0 && present < n_shapes) ++interrupted;

    Database db = Database::open(file);
    const ImportReport r = import_collection(db, c);
    EXPECT_EQ(r.written + present, n_shapes);
    EXPECT_EQ(r.skipped, present);
    EXPECT_EQ(check_consistent(file, c), n_shapes);
  }
  EXPECT_GE(interrupted, 1) << "no kill landed in the middle of the import";
}

// Many kills spread over the whole import, so some land inside a commit or a WAL checkpoint:
// each database must still open, pass integrity_check and hold whole batches of intact shapes.
TEST(ImportCollection, SurvivesSigkillAtManyMoments) {
  const auto dir = partsynth::testing::scratch_dir();
  const Collection c = box_collection(200, 13);
  double full = 0;
  {
    Database db = Database::create_or_open(dir / "reference.psdb");
    const auto t0 = Clock::now();
    import_collection(db, c);
    full = seconds_since(t0);
  }
  const int kills = 16;
  int histogram[3] = {0, 0, 0};  // none, some, all shapes stored
  for (int k = 0; k < kills; ++k) {
    SCOPED_TRACE("kill " + std::to_string(k));
    const auto file = dir / ("kill-" + std::to_string(k) + ".psdb");
    ASSERT_TRUE(import_and_kill(file, c, 0, full * (k + 0.5) / kills));
    const int present = check_consistent(file, c);
    ++histogram[present == 0 ? 0 : present < 200 ? 1 : 2];
    std::filesystem::remove(file);
  }
  std::printf("%d kills: %d before the first commit, %d part way, %d after the end\n", kills,
              histogram[0], histogram[1], histogram[2]);
}

// Timings are printed for information only: speed is measured by bench/import_bench.cpp.
TEST(ImportCollection, WritesSkipsAndLoadsFourHundredShapesOfFiveThousandFaces) {
  const Collection c = box_collection(400, 20);  // 4800 faces each
  Database db = Database::create_or_open(partsynth::testing::scratch_dir() / "c.psdb");
  const auto t0 = Clock::now();
  const ImportReport r = import_collection(db, c);
  const double write = seconds_since(t0);
  EXPECT_EQ(r.written, 400);
  const auto t1 = Clock::now();
  const ImportReport again = import_collection(db, c);
  const double skip = seconds_since(t1);
  EXPECT_EQ(again.skipped, 400);
  const auto t2 = Clock::now();
  const Collection back = db.load_collection();
  const double load = seconds_since(t2);
  EXPECT_EQ(back.shapes.size(), 400u);
  std::printf("400 shapes x 4800 faces: write %.3f s, re-run (all skipped) %.3f s, load %.3f s\n",
              write, skip, load);
}

#include "partsynth/store/sqlite.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "partsynth/core/error.h"
#include "test_data.h"

using namespace partsynth;
using namespace partsynth::sqlite;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {

Connection scratch_connection() {
  Connection c = Connection::open(partsynth::testing::scratch_dir() / "t.db",
                                  SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  c.exec("CREATE TABLE t(x INTEGER)");
  return c;
}

int64_t count(Connection& c) {
  Statement q(c, "SELECT count(*) FROM t");
  q.step();
  return q.column_int64(0);
}

}  // namespace

TEST(Sqlite, ErrorsAreStoreErrorsNamingFileAndMessage) {
  Connection c = scratch_connection();
  try {
    Statement q(c, "SELECT * FROM missing");
    ADD_FAILURE() << "expected StoreError";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("t.db"), HasSubstr("no such table: missing")));
  }
  c.exec("CREATE UNIQUE INDEX u ON t(x); INSERT INTO t VALUES (1)");
  Statement ins(c, "INSERT INTO t VALUES (?1)");
  ins.bind(1, int64_t{1});
  try {
    ins.run();
    ADD_FAILURE() << "expected StoreError";
  } catch (const StoreError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("t.db"), HasSubstr("UNIQUE constraint failed")));
  }
  ins.reset();
  ins.bind(1, int64_t{2}).run();  // usable after the failure
  EXPECT_EQ(count(c), 2);
  EXPECT_THROW(c.exec("NOT SQL"), StoreError);
}

TEST(Sqlite, CannotOpenIsStoreError) {
  EXPECT_THROW(Connection::open(partsynth::testing::scratch_dir() / "missing" / "x.db",
                                SQLITE_OPEN_READWRITE),
               StoreError);
}

TEST(Sqlite, TransactionCommitsOrRollsBack) {
  Connection c = scratch_connection();
  {
    Transaction t(c);
    c.exec("INSERT INTO t VALUES (1)");
    EXPECT_TRUE(c.in_transaction());
  }  // no commit: rolled back
  EXPECT_FALSE(c.in_transaction());
  EXPECT_EQ(count(c), 0);
  {
    Transaction t(c);
    c.exec("INSERT INTO t VALUES (1)");
    t.commit();
  }
  EXPECT_EQ(count(c), 1);
}

TEST(Sqlite, NestedTransactionsAreSavepoints) {
  Connection c = scratch_connection();
  {
    Transaction outer(c);
    EXPECT_FALSE(outer.nested());
    c.exec("INSERT INTO t VALUES (1)");
    {
      Transaction inner(c);
      EXPECT_TRUE(inner.nested());
      c.exec("INSERT INTO t VALUES (2)");
    }  // inner rolled back alone
    EXPECT_EQ(count(c), 1);
    {
      Transaction inner(c);
      c.exec("INSERT INTO t VALUES (3)");
      inner.commit();
    }
    EXPECT_TRUE(c.in_transaction());  // released savepoint: still inside the outer transaction
    outer.commit();
  }
  EXPECT_EQ(count(c), 2);
}

TEST(Sqlite, BlobsAndTextRoundTrip) {
  Connection c = scratch_connection();
  c.exec("CREATE TABLE b(t TEXT, d BLOB)");
  const std::string bytes("\0\1\2\xff", 4);
  Statement ins(c, "INSERT INTO b VALUES (?1, ?2)");
  ins.bind_text(1, std::string("a\0b", 3)).bind_blob(2, bytes.data(), bytes.size()).run();
  ins.reset();
  ins.bind_null(1).bind_blob(2, nullptr, 0).run();
  Statement q(c, "SELECT t, d, d IS NULL FROM b ORDER BY rowid");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.column_text(0), std::string("a\0b", 3));
  EXPECT_EQ(q.column_blob(1), bytes);
  ASSERT_TRUE(q.step());
  EXPECT_TRUE(q.is_null(0));
  EXPECT_EQ(q.column_text(0), "");
  EXPECT_EQ(q.column_blob(1), "");
  EXPECT_EQ(q.column_int64(2), 0);  // an empty blob is not NULL
  EXPECT_FALSE(q.step());
}

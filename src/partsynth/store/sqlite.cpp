#include "partsynth/store/sqlite.h"

#include <sqlite3.h>

#include <utility>

#include "partsynth/core/error.h"

namespace partsynth::sqlite {

// ---------------------------------------------------------------------------------------------
// Connection

Connection Connection::open(const std::filesystem::path& file, int flags) {
  Connection c;
  c.file_ = file.string();
  sqlite3* db = nullptr;
  int rc = sqlite3_open_v2(c.file_.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    sqlite3_close_v2(db);
    throw StoreError(c.file_ + ": cannot open: " + msg);
  }
  c.db_ = db;
  sqlite3_extended_result_codes(db, 1);
  return c;
}

Connection::~Connection() {
  if (db_) sqlite3_close_v2(db_);
}

Connection::Connection(Connection&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), file_(std::move(other.file_)) {}

Connection& Connection::operator=(Connection&& other) noexcept {
  if (this != &other) {
    if (db_) sqlite3_close_v2(db_);
    db_ = std::exchange(other.db_, nullptr);
    file_ = std::move(other.file_);
  }
  return *this;
}

void Connection::exec(const std::string& sql, std::string_view context) {
  char* err = nullptr;
  int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    fail_plain(std::string(context.empty() ? std::string_view(sql) : context) + ": " + msg);
  }
}

void Connection::check(int rc, std::string_view context) const {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  fail(context);
}

void Connection::fail(std::string_view context) const {
  std::string msg = db_ ? sqlite3_errmsg(db_) : "no connection";
  throw StoreError(file_ + ": " + std::string(context) + ": " + msg);
}

void Connection::fail_plain(std::string_view message) const {
  throw StoreError(file_ + ": " + std::string(message));
}

bool Connection::in_transaction() const { return db_ && sqlite3_get_autocommit(db_) == 0; }

// ---------------------------------------------------------------------------------------------
// Statement

Statement::Statement(Connection& conn, std::string_view sql, bool persistent) : conn_(&conn) {
  int rc = sqlite3_prepare_v3(conn.get(), sql.data(), static_cast<int>(sql.size()),
                              persistent ? SQLITE_PREPARE_PERSISTENT : 0, &stmt_, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt_);
    stmt_ = nullptr;
    conn.fail("prepare \"" + std::string(sql) + "\"");
  }
}

Statement::~Statement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& other) noexcept
    : conn_(other.conn_), stmt_(std::exchange(other.stmt_, nullptr)) {}

Statement& Statement::bind(int i, int64_t value) {
  conn_->check(sqlite3_bind_int64(stmt_, i, value), "bind");
  return *this;
}

Statement& Statement::bind(int i, int value) { return bind(i, static_cast<int64_t>(value)); }

Statement& Statement::bind(int i, double value) {
  conn_->check(sqlite3_bind_double(stmt_, i, value), "bind");
  return *this;
}

Statement& Statement::bind_text(int i, std::string_view value) {
  conn_->check(
      sqlite3_bind_text64(stmt_, i, value.data(), value.size(), SQLITE_TRANSIENT, SQLITE_UTF8),
      "bind");
  return *this;
}

Statement& Statement::bind_blob(int i, const void* data, size_t size) {
  int rc = size == 0 ? sqlite3_bind_zeroblob(stmt_, i, 0)
                     : sqlite3_bind_blob64(stmt_, i, data, size, SQLITE_STATIC);
  conn_->check(rc, "bind");
  return *this;
}

Statement& Statement::bind_null(int i) {
  conn_->check(sqlite3_bind_null(stmt_, i), "bind");
  return *this;
}

bool Statement::step() {
  int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // sqlite3_errmsg still describes the failure here; reset afterwards so the statement is usable.
  std::string_view text = sql();
  std::string context = "\"" + std::string(text.substr(0, 60)) + (text.size() > 60 ? "…\"" : "\"");
  std::string msg = sqlite3_errmsg(conn_->get());
  sqlite3_reset(stmt_);
  conn_->fail_plain(context + ": " + msg);
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() noexcept {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::is_null(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }

int64_t Statement::column_int64(int c) const { return sqlite3_column_int64(stmt_, c); }

double Statement::column_double(int c) const { return sqlite3_column_double(stmt_, c); }

std::string Statement::column_text(int c) const {
  const auto* p = sqlite3_column_text(stmt_, c);
  int n = sqlite3_column_bytes(stmt_, c);
  return p ? std::string(reinterpret_cast<const char*>(p), static_cast<size_t>(n)) : std::string();
}

std::string_view Statement::column_blob(int c) const {
  const void* p = sqlite3_column_blob(stmt_, c);
  int n = sqlite3_column_bytes(stmt_, c);
  if (!p || n <= 0) return {};
  return {static_cast<const char*>(p), static_cast<size_t>(n)};
}

std::string_view Statement::sql() const {
  const char* s = sqlite3_sql(stmt_);
  return s ? std::string_view(s) : std::string_view();
}

// ---------------------------------------------------------------------------------------------
// Transaction

namespace {
constexpr const char* k_savepoint = "partsynth_nested";
}

Transaction::Transaction(Connection& conn, Mode mode) : conn_(conn) {
  if (conn.in_transaction()) {
    // Savepoints with the same name nest: RELEASE / ROLLBACK TO act on the innermost one.
    savepoint_ = k_savepoint;
    conn.exec(std::string("SAVEPOINT ") + k_savepoint, "begin nested transaction");
  } else {
    conn.exec(mode == Mode::immediate ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED", "begin transaction");
  }
}

Transaction::~Transaction() {
  if (!done_) rollback();
}

void Transaction::commit() {
  if (done_) return;
  try {
    if (nested())
      conn_.exec("RELEASE " + savepoint_, "release nested transaction");
    else
      conn_.exec("COMMIT", "commit");
  } catch (...) {
    rollback();
    throw;
  }
  done_ = true;
}

void Transaction::rollback() noexcept {
  done_ = true;
  // After some errors (SQLITE_FULL, IOERR, …) SQLite has already rolled back the whole
  // transaction; then there is nothing to undo here.
  if (!conn_.in_transaction()) return;
  if (nested()) {
    sqlite3_exec(conn_.get(), ("ROLLBACK TO " + savepoint_).c_str(), nullptr, nullptr, nullptr);
    sqlite3_exec(conn_.get(), ("RELEASE " + savepoint_).c_str(), nullptr, nullptr, nullptr);
  } else {
    sqlite3_exec(conn_.get(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

}  // namespace partsynth::sqlite

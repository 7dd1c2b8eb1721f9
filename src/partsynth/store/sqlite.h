#pragma once
/// Small RAII wrappers over the SQLite C API: a connection, a prepared statement and a
/// transaction. Every SQLite failure is turned into a StoreError "FILE: CONTEXT: sqlite message".
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace partsynth::sqlite {

/// An open SQLite connection (closed by the destructor). Not thread-safe; movable, not copyable.
class Connection {
 public:
  /// Open `file` with sqlite3_open_v2 `flags` (SQLITE_OPEN_*); throws StoreError "FILE: cannot
  /// open: MESSAGE" on failure. Sets extended result codes.
  static Connection open(const std::filesystem::path& file, int flags);

  Connection() = default;
  ~Connection();
  Connection(Connection&& other) noexcept;
  Connection& operator=(Connection&& other) noexcept;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// Run one or more SQL statements without results; throws StoreError naming `context`
  /// (defaults to the SQL text) on failure.
  void exec(const std::string& sql, std::string_view context = {});
  /// Throw StoreError "FILE: CONTEXT: sqlite3_errmsg" when rc is not SQLITE_OK/ROW/DONE.
  void check(int rc, std::string_view context) const;
  /// Throw StoreError "FILE: CONTEXT: sqlite3_errmsg" unconditionally.
  [[noreturn]] void fail(std::string_view context) const;
  /// Throw StoreError "FILE: MESSAGE" (no SQLite message appended).
  [[noreturn]] void fail_plain(std::string_view message) const;

  /// True while a transaction is open on this connection (sqlite3_get_autocommit is false).
  bool in_transaction() const;
  /// The raw handle (never null after a successful open).
  sqlite3* get() const { return db_; }
  /// The file name used in error messages.
  const std::string& file() const { return file_; }

 private:
  sqlite3* db_ = nullptr;
  std::string file_;
};

/// A prepared statement on a Connection (finalized by the destructor). The Connection must
/// outlive it. Parameters are 1-based, columns 0-based, as in the C API.
class Statement {
 public:
  /// Prepare `sql` (one statement); `persistent` hints SQLite that it will be reused many times.
  /// Throws StoreError on a syntax error or a missing table.
  Statement(Connection& conn, std::string_view sql, bool persistent = true);
  ~Statement();
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&&) = delete;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  /// Bind a 64-bit integer to parameter i.
  Statement& bind(int i, int64_t value);
  /// Bind an integer to parameter i.
  Statement& bind(int i, int value);
  /// Bind a double to parameter i.
  Statement& bind(int i, double value);
  /// Bind text to parameter i (copied by SQLite, so temporaries are fine).
  Statement& bind_text(int i, std::string_view value);
  /// Bind a blob to parameter i. The bytes are NOT copied: they must stay alive until the
  /// statement is stepped to completion or reset. An empty blob is stored as a zero-length blob.
  Statement& bind_blob(int i, const void* data, size_t size);
  /// Bind SQL NULL to parameter i.
  Statement& bind_null(int i);

  /// Step once: true when a row is available, false when done; throws StoreError on failure.
  bool step();
  /// Step to completion, expecting no rows (INSERT/UPDATE/DELETE/DDL).
  void run();
  /// Reset so the statement can be run again, and clear its bindings. Never throws.
  void reset() noexcept;

  /// True when column c of the current row is SQL NULL.
  bool is_null(int c) const;
  /// Column c of the current row as a 64-bit integer.
  int64_t column_int64(int c) const;
  /// Column c of the current row as a double.
  double column_double(int c) const;
  /// Column c of the current row as text ("" for NULL).
  std::string column_text(int c) const;
  /// Column c of the current row as raw bytes (empty view for NULL or a zero-length blob). The
  /// view is valid until the next step/reset.
  std::string_view column_blob(int c) const;

  /// The SQL text as prepared (owned by SQLite; valid while the statement lives).
  std::string_view sql() const;

 private:
  Connection* conn_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// Resets a statement when the scope ends, so cached statements never hold read locks or
/// dangling blob bindings.
class ResetGuard {
 public:
  /// Guard `stmt`; it is reset (and its bindings cleared) by the destructor.
  explicit ResetGuard(Statement& stmt) : stmt_(stmt) {}
  ~ResetGuard() { stmt_.reset(); }
  ResetGuard(const ResetGuard&) = delete;
  ResetGuard& operator=(const ResetGuard&) = delete;

 private:
  Statement& stmt_;
};

/// A transaction scope. At the outermost level it runs BEGIN (DEFERRED or IMMEDIATE) … COMMIT;
/// inside an already open transaction it uses a SAVEPOINT, so it joins the outer transaction but
/// a failure inside it can still be undone on its own. Without commit(), the destructor rolls
/// back (ignoring errors: SQLite may already have rolled back after an I/O error).
class Transaction {
 public:
  enum class Mode {
    deferred,   ///< take locks lazily (read snapshots)
    immediate,  ///< take the write lock at once (writers; avoids deadlock on lock upgrade)
  };
  /// Begin a transaction (or a savepoint when one is already open); throws StoreError.
  explicit Transaction(Connection& conn, Mode mode = Mode::immediate);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  /// COMMIT (or RELEASE the savepoint). On failure rolls back and throws StoreError.
  void commit();
  /// True when this scope is a savepoint inside an outer transaction.
  bool nested() const { return !savepoint_.empty(); }

 private:
  void rollback() noexcept;
  Connection& conn_;
  std::string savepoint_;  ///< "" for an outermost transaction
  bool done_ = false;
};

}  // namespace partsynth::sqlite

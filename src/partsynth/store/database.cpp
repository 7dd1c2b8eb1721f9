#include "partsynth/store/database.h"

#include <sqlite3.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string_view>
#include <system_error>
#include <unordered_map>

#include "partsynth/core/content_hash.h"
#include "partsynth/core/coordinate_range.h"
#include "partsynth/core/error.h"
#include "partsynth/core/mesh_shape.h"
#include "partsynth/core/parse_number.h"
#include "partsynth/store/blob_codec.h"
#include "partsynth/store/sqlite.h"

namespace partsynth {

using sqlite::Connection;
using sqlite::ResetGuard;
using sqlite::Statement;
using sqlite::Transaction;

namespace {

// Column order puts the small columns before the blobs, so listing shapes and comparing
// hashes never has to walk a blob's overflow pages.
constexpr const char* k_schema = R"sql(
CREATE TABLE meta(
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE labels(
  id   INTEGER PRIMARY KEY,
  name TEXT UNIQUE NOT NULL,
  r REAL, g REAL, b REAL
);
CREATE TABLE shapes(
  id              INTEGER PRIMARY KEY AUTOINCREMENT,
  name            TEXT UNIQUE NOT NULL,
  source_path     TEXT,
  content_hash    TEXT NOT NULL,
  num_vertices    INT,
  num_faces       INT,
  component_names TEXT,
  vertices        BLOB,
  faces           BLOB,
  labels          BLOB,
  components      BLOB
);
CREATE TABLE results(
  stage         TEXT NOT NULL,
  shape         TEXT NOT NULL,
  settings_hash TEXT NOT NULL,
  content_hash  TEXT NOT NULL,
  data          BLOB,
  PRIMARY KEY(stage, shape)
);
)sql";

constexpr const char* k_created_by = "partsynth 0.1";

/// Page size of new databases: shapes are stored as blobs of tens of kilobytes, which larger
/// pages store with fewer overflow pages.
constexpr int k_page_size = 16384;

constexpr const char* k_shape_columns =
    "name, source_path, content_hash, num_vertices, num_faces, component_names, vertices, faces, "
    "labels, components";

/// Run a single-value query with the raw API; returns the SQLite result code (SQLITE_OK on
/// success, `out` untouched when there is no row). Used while validating a file that may not be
/// a database at all, where the error code matters.
int query_int(sqlite3* db, const char* sql, int64_t& out) {
  sqlite3_stmt* st = nullptr;
  int rc = sqlite3_prepare_v2(db, sql, -1, &st, nullptr);
  if (rc == SQLITE_OK) {
    rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
      out = sqlite3_column_int64(st, 0);
      rc = SQLITE_OK;
    } else if (rc == SQLITE_DONE) {
      rc = SQLITE_OK;
    }
  }
  sqlite3_finalize(st);
  return rc;
}

int query_text(sqlite3* db, const char* sql, std::optional<std::string>& out) {
  sqlite3_stmt* st = nullptr;
  int rc = sqlite3_prepare_v2(db, sql, -1, &st, nullptr);
  if (rc == SQLITE_OK) {
    rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) {
      const auto* p = sqlite3_column_text(st, 0);
      out = p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
      rc = SQLITE_OK;
    } else if (rc == SQLITE_DONE) {
      rc = SQLITE_OK;
    }
  }
  sqlite3_finalize(st);
  return rc;
}

[[noreturn]] void not_partsynth(const Connection& c) { c.fail_plain("not a partsynth database"); }

/// Check a validation query's result code: a file that is not SQLite at all gives SQLITE_NOTADB.
void check_probe(const Connection& c, int rc, std::string_view what) {
  if (rc == SQLITE_OK) return;
  if ((rc & 0xff) == SQLITE_NOTADB) not_partsynth(c);
  c.fail(what);
}

/// True when the file holds no tables and no application id (a new or zero-length file).
bool is_blank(const Connection& c) {
  int64_t app = 0, tables = 0;
  check_probe(c, query_int(c.get(), "PRAGMA application_id", app), "read header");
  check_probe(c, query_int(c.get(), "SELECT count(*) FROM sqlite_master", tables), "read schema");
  return app == 0 && tables == 0;
}

/// Check that the open file is a partsynth database of our schema version, changing nothing.
void validate(const Connection& c) {
  int64_t app = 0, user_version = 0, has_meta = 0;
  check_probe(c, query_int(c.get(), "PRAGMA application_id", app), "read header");
  check_probe(c, query_int(c.get(), "PRAGMA user_version", user_version), "read header");
  check_probe(
      c,
      query_int(c.get(), "SELECT count(*) FROM sqlite_master WHERE type='table' AND name='meta'",
                has_meta),
      "read schema");
  // A partsynth file carries our application id; a file without any id also counts when its
  // meta table names a schema version (e.g. written by hand or by a tool that skipped the pragma).
  if (app != Database::k_application_id && app != 0) not_partsynth(c);
  std::optional<std::string> meta_text;
  if (has_meta)
    check_probe(c,
                query_text(c.get(), "SELECT value FROM meta WHERE key='schema_version'", meta_text),
                "read meta");
  const std::optional<int64_t> meta_version =
      meta_text ? to_int<int64_t>(*meta_text) : std::nullopt;
  if (app == 0 && !meta_version) not_partsynth(c);
  if (meta_text && !meta_version)
    c.fail_plain("corrupt partsynth database: meta schema_version is '" + *meta_text + "'");

  // user_version is authoritative; a disagreeing meta entry is reported as the version found.
  int64_t version = app == Database::k_application_id ? user_version : *meta_version;
  if (version == Database::k_schema_version && meta_version && *meta_version != version)
    version = *meta_version;
  if (version != Database::k_schema_version)
    c.fail_plain("schema version " + std::to_string(version) + ", this partsynth reads version " +
                 std::to_string(Database::k_schema_version));
  if (!meta_version) c.fail_plain("corrupt partsynth database: meta schema_version is missing");
}

/// Busy timeout first: everything after it may wait for another process's lock.
void set_busy_timeout(Connection& c) {
  c.check(sqlite3_busy_timeout(c.get(), Database::k_busy_timeout_ms), "set busy timeout");
}

/// WAL journal + synchronous=NORMAL: commits are atomic against process kills and power loss
/// (a power loss may drop the last commits, never corrupt). Where WAL is unavailable (some
/// network file systems) fall back to the rollback journal with synchronous=FULL, which is
/// equally consistent.
void set_journal(Connection& c) {
  std::optional<std::string> mode;
  c.check(query_text(c.get(), "PRAGMA journal_mode=WAL", mode), "set journal mode");
  if (mode && *mode == "wal")
    c.exec("PRAGMA synchronous=NORMAL", "set synchronous");
  else
    c.exec("PRAGMA synchronous=FULL", "set synchronous");
}

std::string sql_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) {
    if (ch == '\'') out += '\'';
    out += ch;
  }
  return out + "'";
}

void initialize(Connection& c) {
  c.exec(k_schema, "create schema");
  c.exec("PRAGMA application_id=" + std::to_string(Database::k_application_id),
         "set application id");
  c.exec("PRAGMA user_version=" + std::to_string(Database::k_schema_version), "set user version");
  c.exec("INSERT INTO meta(key, value) VALUES ('schema_version', " +
             sql_quote(std::to_string(Database::k_schema_version)) + "), ('created_by', " +
             sql_quote(k_created_by) + ")",
         "write meta");
}

bool reserved_meta_key(const std::string& key) {
  return key == "schema_version" || key == "created_by";
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct Database::Impl {
  std::filesystem::path path;
  Connection conn;
  std::unordered_map<std::string, std::unique_ptr<Statement>> statements;

  /// The cached prepared statement for `sql`, prepared on first use.
  Statement& stmt(std::string_view sql) {
    std::string key(sql);
    auto it = statements.find(key);
    if (it == statements.end())
      it = statements.emplace(std::move(key), std::make_unique<Statement>(conn, sql)).first;
    return *it->second;
  }

  std::string file() const { return conn.file(); }

  [[noreturn]] void corrupt(const std::string& shape, const std::string& column,
                            const std::string& problem) const {
    throw StoreError(file() + ": shape " + shape + ": " + column + ": " + problem);
  }

  /// StoreError unless blob `column` of shape `shape` has `expected` bytes (`count` items).
  void expect_blob_size(const std::string& shape, std::string_view blob, const char* column,
                        int64_t expected, const char* count_name, int64_t count) const {
    if (static_cast<int64_t>(blob.size()) != expected)
      corrupt(shape, column,
              "blob has " + std::to_string(blob.size()) + " bytes, expected " +
                  std::to_string(expected) + " (" + count_name + " " + std::to_string(count) + ")");
  }

  Database::ShapeRow read_row(const Statement& q) const {
    Database::ShapeRow r;
    r.id = q.column_int64(0);
    r.name = q.column_text(1);
    r.source_path = q.column_text(2);
    r.content_hash = q.column_text(3);
    r.num_vertices = static_cast<int>(q.column_int64(4));
    r.num_faces = static_cast<int>(q.column_int64(5));
    return r;
  }

  /// Decode a row selected with k_shape_columns, validating every column.
  Shape read_shape(const Statement& q) const {
    Shape s;
    s.name = q.column_text(0);
    s.source_path = q.column_text(1);
    const std::string stored_hash = q.column_text(2);
    const int64_t nv = q.column_int64(3), nf = q.column_int64(4);
    if (nv < 0 || nv > INT32_MAX)
      corrupt(s.name, "num_vertices", "invalid count " + std::to_string(nv));
    if (nf < 0 || nf > INT32_MAX)
      corrupt(s.name, "num_faces", "invalid count " + std::to_string(nf));
    auto expect_size = [&](std::string_view blob, const char* column, int64_t expected,
                           const char* count_name, int64_t count) {
      expect_blob_size(s.name, blob, column, expected, count_name, count);
    };
    const std::string names = q.column_text(5);
    const std::string_view vb = q.column_blob(6), fb = q.column_blob(7), lb = q.column_blob(8),
                           cb = q.column_blob(9);
    expect_size(vb, "vertices", nv * 3 * 8, "num_vertices", nv);
    expect_size(fb, "faces", nf * 3 * 4, "num_faces", nf);
    expect_size(lb, "labels", nf * 4, "num_faces", nf);
    expect_size(cb, "components", nf * 4, "num_faces", nf);
    s.mesh.V = decode_vertices(vb, static_cast<int>(nv));
    s.mesh.F = decode_int32(fb, static_cast<int>(nf), 3);
    s.labels = decode_int32_vector(lb, static_cast<int>(nf));
    s.components = decode_int32_vector(cb, static_cast<int>(nf));
    if (!names.empty()) {
      auto decoded = decode_string_array(names);
      if (!decoded) corrupt(s.name, "component_names", "not a JSON array of strings");
      s.component_names = std::move(*decoded);
    }
    const std::string actual_hash = to_hex(shape_content_hash(s));
    if (actual_hash != stored_hash)
      corrupt(s.name, "content_hash",
              "stored " + stored_hash + " but the stored data hashes to " + actual_hash);
    return s;
  }

  int64_t label_count() {
    Statement& q = stmt("SELECT count(*) FROM labels");
    ResetGuard g(q);
    q.step();
    return q.column_int64(0);
  }
};

Database::Database(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Database::~Database() = default;
Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&&) noexcept = default;

Database Database::open(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status))
    throw StoreError(file.string() + ": cannot open: no such file");
  if (std::filesystem::is_directory(status))
    throw StoreError(file.string() + ": cannot open: is a directory");
  auto impl = std::make_unique<Impl>();
  impl->path = file;
  impl->conn = Connection::open(file, SQLITE_OPEN_READWRITE);
  set_busy_timeout(impl->conn);
  validate(impl->conn);
  set_journal(impl->conn);
  return Database(std::move(impl));
}

Database Database::create_or_open(const std::filesystem::path& file) {
  std::error_code ec;
  const auto parent = file.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw StoreError(file.string() + ": cannot create: folder " + parent.string() +
                     " does not exist");
  if (std::filesystem::is_directory(file, ec))
    throw StoreError(file.string() + ": cannot open: is a directory");
  auto impl = std::make_unique<Impl>();
  impl->path = file;
  impl->conn = Connection::open(file, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  Connection& c = impl->conn;
  set_busy_timeout(c);
  if (is_blank(c)) {
    c.exec("PRAGMA page_size=" + std::to_string(k_page_size), "set page size");
    set_journal(c);
    Transaction t(c, Transaction::Mode::immediate);
    if (is_blank(c)) initialize(c);  // another process may have initialized it meanwhile
    t.commit();
  }
  validate(c);
  set_journal(c);
  return Database(std::move(impl));
}

const std::filesystem::path& Database::path() const { return impl_->path; }

// --- metadata ----------------------------------------------------------------------------------

void Database::set_meta(const std::string& key, const std::string& value) {
  if (reserved_meta_key(key))
    throw UsageError("meta key " + key + " is managed by the store and cannot be set");
  Statement& q = impl_->stmt(
      "INSERT INTO meta(key, value) VALUES (?1, ?2) ON CONFLICT(key) DO UPDATE SET value = "
      "excluded.value");
  ResetGuard g(q);
  q.bind_text(1, key).bind_text(2, value).run();
}

std::optional<std::string> Database::meta(const std::string& key) const {
  Statement& q = impl_->stmt("SELECT value FROM meta WHERE key = ?1");
  ResetGuard g(q);
  q.bind_text(1, key);
  if (!q.step()) return std::nullopt;
  return q.column_text(0);
}

// --- labels ------------------------------------------------------------------------------------

LabelSet Database::labels() const {
  Statement& q = impl_->stmt("SELECT id, name, r, g, b FROM labels ORDER BY id");
  ResetGuard g(q);
  LabelSet out;
  while (q.step()) {
    const int64_t id = q.column_int64(0);
    if (id != out.size())
      impl_->conn.fail_plain("labels: ids are not 0.." + std::to_string(out.size()) +
                             " (found id " + std::to_string(id) + ")");
    out.names.push_back(q.column_text(1));
    out.colors.push_back({static_cast<float>(q.column_double(2)),
                          static_cast<float>(q.column_double(3)),
                          static_cast<float>(q.column_double(4))});
  }
  return out;
}

void Database::put_labels(const LabelSet& labels) {
  for (int i = 0; i < labels.size(); ++i) {
    if (labels.names[i].empty()) throw UsageError("label " + std::to_string(i) + " has no name");
    for (int j = 0; j < i; ++j)
      if (labels.names[j] == labels.names[i])
        throw UsageError("label name '" + labels.names[i] + "' appears twice (labels " +
                         std::to_string(j) + " and " + std::to_string(i) + ")");
  }
  Transaction t(impl_->conn);
  {
    Statement& del = impl_->stmt("DELETE FROM labels");
    ResetGuard g(del);
    del.run();
  }
  Statement& ins = impl_->stmt("INSERT INTO labels(id, name, r, g, b) VALUES (?1, ?2, ?3, ?4, ?5)");
  for (int i = 0; i < labels.size(); ++i) {
    const Color c =
        i < static_cast<int>(labels.colors.size()) ? labels.colors[i] : palette_color(i);
    ResetGuard g(ins);
    ins.bind(1, int64_t{i}).bind_text(2, labels.names[i]);
    for (int k = 0; k < 3; ++k) ins.bind(3 + k, static_cast<double>(c[k]));
    ins.run();
  }
  t.commit();
}

// --- shapes ------------------------------------------------------------------------------------

std::vector<Database::ShapeRow> Database::list_shapes() const {
  Statement& q = impl_->stmt(
      "SELECT id, name, source_path, content_hash, num_vertices, num_faces FROM shapes ORDER BY "
      "id");
  ResetGuard g(q);
  std::vector<ShapeRow> out;
  while (q.step()) out.push_back(impl_->read_row(q));
  return out;
}

std::vector<Database::ShapeLabels> Database::list_shape_labels() const {
  Statement& q = impl_->stmt(
      "SELECT id, name, source_path, content_hash, num_vertices, num_faces, labels, components "
      "FROM shapes ORDER BY id");
  ResetGuard g(q);
  std::vector<ShapeLabels> out;
  while (q.step()) {
    ShapeLabels s;
    s.row = impl_->read_row(q);
    const int64_t nf = q.column_int64(5);
    if (nf < 0 || nf > INT32_MAX)
      impl_->corrupt(s.row.name, "num_faces", "invalid count " + std::to_string(nf));
    const std::string_view lb = q.column_blob(6), cb = q.column_blob(7);
    impl_->expect_blob_size(s.row.name, lb, "labels", nf * 4, "num_faces", nf);
    impl_->expect_blob_size(s.row.name, cb, "components", nf * 4, "num_faces", nf);
    s.labels = decode_int32_vector(lb, static_cast<int>(nf));
    s.components = decode_int32_vector(cb, static_cast<int>(nf));
    out.push_back(std::move(s));
  }
  return out;
}

std::optional<Database::ShapeRow> Database::find_shape(const std::string& name) const {
  Statement& q = impl_->stmt(
      "SELECT id, name, source_path, content_hash, num_vertices, num_faces FROM shapes WHERE name "
      "= ?1");
  ResetGuard g(q);
  q.bind_text(1, name);
  if (!q.step()) return std::nullopt;
  return impl_->read_row(q);
}

Shape Database::load_shape(const std::string& name) const {
  static const std::string sql =
      std::string("SELECT ") + k_shape_columns + " FROM shapes WHERE name = ?1";
  Statement& q = impl_->stmt(sql);
  ResetGuard g(q);
  q.bind_text(1, name);
  if (!q.step()) throw UsageError("no shape named " + name + " in " + impl_->file());
  return impl_->read_shape(q);
}

std::string Database::geometry_hash(const std::string& name) const {
  Statement& q =
      impl_->stmt("SELECT num_vertices, num_faces, vertices, faces FROM shapes WHERE name = ?1");
  ResetGuard g(q);
  q.bind_text(1, name);
  if (!q.step()) throw UsageError("no shape named " + name + " in " + impl_->file());
  const std::string_view vb = q.column_blob(2), fb = q.column_blob(3);
  Hasher h;
  h.str("geometry").i64(q.column_int64(0)).i64(q.column_int64(1));
  h.i64(static_cast<int64_t>(vb.size())).bytes(vb.data(), vb.size());
  h.i64(static_cast<int64_t>(fb.size())).bytes(fb.data(), fb.size());
  return h.hex();
}

Collection Database::load_collection() const {
  static const std::string sql =
      std::string("SELECT ") + k_shape_columns + " FROM shapes ORDER BY id";
  Transaction t(impl_->conn, Transaction::Mode::deferred);  // one snapshot for labels and shapes
  Collection c;
  c.family = meta("family").value_or("");
  c.labels = labels();
  {
    Statement& q = impl_->stmt(sql);
    ResetGuard g(q);
    while (q.step()) c.shapes.push_back(impl_->read_shape(q));
  }
  t.commit();
  return c;
}

namespace {

/// Throw InputError for a shape that is inconsistent in itself or with `num_labels`.
void validate_shape(const Shape& s, int64_t num_labels) {
  const Mesh& m = s.mesh;
  const int nf = m.num_faces();
  auto bad = [&](const std::string& element, const std::string& problem) {
    throw InputError(s.name, element, problem);
  };
  if (const MeshShapeProblem p = mesh_shape_problem(m.V, m.F)) bad(p.element, p.problem);
  if (s.labels.size() != nf)
    bad("labels",
        std::to_string(s.labels.size()) + " entries for " + std::to_string(nf) + " faces");
  if (s.components.size() != nf)
    bad("components",
        std::to_string(s.components.size()) + " entries for " + std::to_string(nf) + " faces");
  if (const int v = first_vertex_out_of_range(m.V); v >= 0)
    bad("vertex " + std::to_string(v), coordinate_range_problem(m.V, v));
  if (nf == 0) return;
  if (s.labels.minCoeff() < -1 || s.labels.maxCoeff() >= num_labels)
    for (int f = 0; f < nf; ++f)
      if (s.labels[f] < -1 || s.labels[f] >= num_labels)
        bad("face " + std::to_string(f),
            "label " + std::to_string(s.labels[f]) + " out of range (the database has " +
                std::to_string(num_labels) + " labels; store the label set first)");
  if (s.components.minCoeff() < 0)
    for (int f = 0; f < nf; ++f)
      if (s.components[f] < 0)
        bad("face " + std::to_string(f),
            "negative component id " + std::to_string(s.components[f]));
}

}  // namespace

bool Database::put_shape(const Shape& shape) {
  if (shape.name.empty()) throw UsageError("put_shape: the shape has no name");
  Transaction t(impl_->conn);
  validate_shape(shape, impl_->label_count());
  const std::string hash = to_hex(shape_content_hash(shape));
  std::string names;
  try {
    names = encode_string_array(shape.component_names);
  } catch (const nlohmann::json::type_error&) {
    throw InputError(shape.name, "component names", "a name is not valid UTF-8");
  }
  {
    Statement& q = impl_->stmt(
        "SELECT content_hash, source_path, component_names FROM shapes WHERE name = ?1");
    ResetGuard g(q);
    q.bind_text(1, shape.name);
    if (q.step() && q.column_text(0) == hash && q.column_text(1) == shape.source_path &&
        q.column_text(2) == names) {
      t.commit();
      return false;
    }
  }
  const std::string V = encode_vertices(shape.mesh.V), F = encode_int32(shape.mesh.F),
                    L = encode_int32(shape.labels), C = encode_int32(shape.components);
  Statement& up = impl_->stmt(
      "INSERT INTO shapes(name, source_path, content_hash, num_vertices, num_faces, "
      "component_names, vertices, faces, labels, components) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) "
      "ON CONFLICT(name) DO UPDATE SET source_path = excluded.source_path, "
      "content_hash = excluded.content_hash, num_vertices = excluded.num_vertices, "
      "num_faces = excluded.num_faces, component_names = excluded.component_names, "
      "vertices = excluded.vertices, faces = excluded.faces, labels = excluded.labels, "
      "components = excluded.components");
  {
    ResetGuard g(up);
    up.bind_text(1, shape.name)
        .bind_text(2, shape.source_path)
        .bind_text(3, hash)
        .bind(4, int64_t{shape.mesh.num_vertices()})
        .bind(5, int64_t{shape.num_faces()})
        .bind_text(6, names)
        .bind_blob(7, V.data(), V.size())
        .bind_blob(8, F.data(), F.size())
        .bind_blob(9, L.data(), L.size())
        .bind_blob(10, C.data(), C.size());
    up.run();
  }
  t.commit();
  return true;
}

void Database::remove_shape(const std::string& name) {
  Transaction t(impl_->conn);
  {
    Statement& q = impl_->stmt("DELETE FROM shapes WHERE name = ?1");
    ResetGuard g(q);
    q.bind_text(1, name).run();
  }
  if (sqlite3_changes(impl_->conn.get()) == 0)
    throw UsageError("no shape named " + name + " in " + impl_->file());
  {
    Statement& q = impl_->stmt("DELETE FROM results WHERE shape = ?1");
    ResetGuard g(q);
    q.bind_text(1, name).run();
  }
  t.commit();
}

// --- stage results -----------------------------------------------------------------------------

void Database::put_result(const std::string& stage, const std::string& shape,
                          const std::string& settings_hash, const std::string& content_hash,
                          const std::string& blob) {
  Statement& q = impl_->stmt(
      "INSERT OR REPLACE INTO results(stage, shape, settings_hash, content_hash, data) "
      "VALUES (?1, ?2, ?3, ?4, ?5)");
  ResetGuard g(q);
  q.bind_text(1, stage)
      .bind_text(2, shape)
      .bind_text(3, settings_hash)
      .bind_text(4, content_hash)
      .bind_blob(5, blob.data(), blob.size());
  q.run();
}

std::optional<std::string> Database::get_result(const std::string& stage, const std::string& shape,
                                                const std::string& settings_hash,
                                                const std::string& content_hash) const {
  Statement& q = impl_->stmt(
      "SELECT data FROM results WHERE stage = ?1 AND shape = ?2 AND settings_hash = ?3 AND "
      "content_hash = ?4");
  ResetGuard g(q);
  q.bind_text(1, stage).bind_text(2, shape).bind_text(3, settings_hash).bind_text(4, content_hash);
  if (!q.step()) return std::nullopt;
  return std::string(q.column_blob(0));
}

void Database::clear_results(const std::string& stage) {
  Statement& q = impl_->stmt("DELETE FROM results WHERE stage = ?1");
  ResetGuard g(q);
  q.bind_text(1, stage).run();
}

// --- transactions ------------------------------------------------------------------------------

void Database::transaction(const std::function<void()>& fn) {
  Transaction t(impl_->conn, Transaction::Mode::immediate);
  fn();
  t.commit();
}

}  // namespace partsynth

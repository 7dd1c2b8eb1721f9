#include "partsynth/store/database.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"
#include "store_test_shapes.h"
#include "test_data.h"

using namespace partsynth;
using namespace partsynth::store_testing;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {

std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The message of the StoreError fn throws ("" and a test failure when it throws nothing).
template <class Error = StoreError, class Fn>
std::string error_of(Fn&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

Database fresh_db(const std::string& name = "c.psdb") {
  Database db = Database::create_or_open(partsynth::testing::scratch_dir() / name);
  db.put_labels(numbered_labels(3));
  return db;
}

}  // namespace

TEST(Database, RoundTripsTinyShapeExactly) {
  Database db = fresh_db();
  const Shape s = tiny_shape();
  EXPECT_TRUE(db.put_shape(s));
  const Shape t = db.load_shape("tiny");
  EXPECT_EQ(t.name, s.name);
  EXPECT_EQ(t.source_path, s.source_path);
  ASSERT_EQ(t.mesh.V.rows(), 4);
  ASSERT_EQ(t.mesh.V.cols(), 3);
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(t.mesh.V(i, k), s.mesh.V(i, k)) << i << "," << k;
      EXPECT_EQ(std::signbit(t.mesh.V(i, k)), std::signbit(s.mesh.V(i, k))) << i << "," << k;
    }
  EXPECT_EQ(t.mesh.F, s.mesh.F);
  EXPECT_EQ(t.labels, s.labels);
  EXPECT_EQ(t.components, s.components);
  EXPECT_EQ(t.component_names, s.component_names);
  EXPECT_EQ(shape_content_hash(t), shape_content_hash(s));

  const auto rows = db.list_shapes();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].name, "tiny");
  EXPECT_EQ(rows[0].source_path, s.source_path);
  EXPECT_EQ(rows[0].content_hash, to_hex(shape_content_hash(s)));
  EXPECT_EQ(rows[0].num_vertices, 4);
  EXPECT_EQ(rows[0].num_faces, 2);
  ASSERT_TRUE(db.find_shape("tiny").has_value());
  EXPECT_EQ(db.find_shape("tiny")->id, rows[0].id);
  EXPECT_FALSE(db.find_shape("other").has_value());
}

TEST(Database, StoresVerticesRowMajorLittleEndian) {
  Database db = fresh_db();
  db.put_shape(tiny_shape());
  const auto file = db.path().string();
  // hex() of the blob: the second double is V(0,1) = -1.5 (row-major), bytes 00..00 f8 bf.
  EXPECT_EQ(raw_sql(file, "SELECT hex(substr(vertices, 9, 8)) FROM shapes"), "000000000000F8BF");
  EXPECT_EQ(raw_sql(file, "SELECT hex(faces) FROM shapes"),
            "000000000100000002000000020000000100000003000000");
  EXPECT_EQ(raw_sql(file, "SELECT hex(labels) FROM shapes"), "01000000FFFFFFFF");
  EXPECT_EQ(raw_sql(file, "SELECT component_names FROM shapes"),
            "[\"seat \\\"main\\\"\",\"leg\\nback\\\\ü\"]");
}

TEST(Database, ReopenKeepsShapesLabelsAndMeta) {
  const auto dir = partsynth::testing::scratch_dir();
  LabelSet labels;
  labels.names = {"back", "seat", "leg"};
  labels.colors = {Color{0.1f, 0.2f, 0.3f}, Color{1.0f, 0.0f, 0.5f}, Color{0.0f, 0.0f, 0.0f}};
  {
    Database db = Database::create_or_open(dir / "c.psdb");
    db.put_labels(labels);
    db.put_shape(tiny_shape("a"));
    db.put_shape(tiny_shape("b"));
    db.set_meta("family", "chairs");
  }
  Database db = Database::open(dir / "c.psdb");
  EXPECT_EQ(db.path(), dir / "c.psdb");
  EXPECT_EQ(db.labels().names, labels.names);
  EXPECT_EQ(db.labels().colors, labels.colors);  // floats survive the REAL round trip
  EXPECT_EQ(db.meta("family"), "chairs");
  EXPECT_EQ(db.meta("schema_version"), "1");
  EXPECT_EQ(db.meta("created_by"), "partsynth 0.1");
  EXPECT_FALSE(db.meta("nothing").has_value());
  const Collection c = db.load_collection();
  EXPECT_EQ(c.family, "chairs");
  EXPECT_EQ(c.labels.names, labels.names);
  ASSERT_EQ(c.shapes.size(), 2u);
  EXPECT_EQ(c.shapes[0].name, "a");
  EXPECT_EQ(c.shapes[1].name, "b");
  EXPECT_EQ(c.shapes[1].mesh.F, tiny_shape().mesh.F);
  // create_or_open on an existing database opens it unchanged.
  Database again = Database::create_or_open(dir / "c.psdb");
  EXPECT_EQ(again.list_shapes().size(), 2u);
  EXPECT_EQ(raw_sql((dir / "c.psdb").string(), "PRAGMA journal_mode"), "wal");
}

TEST(Database, SetMetaRejectsManagedKeys) {
  Database db = fresh_db();
  EXPECT_THROW(db.set_meta("schema_version", "2"), UsageError);
  db.set_meta("family", "a");
  db.set_meta("family", "b");
  EXPECT_EQ(db.meta("family"), "b");
}

TEST(Database, PutShapeSkipsUnchangedAndRewritesChanged) {
  Database db = fresh_db();
  Shape s = tiny_shape();
  EXPECT_TRUE(db.put_shape(s));
  EXPECT_FALSE(db.put_shape(s));  // same content hash: skipped
  const int64_t id = db.find_shape("tiny")->id;
  db.put_shape(tiny_shape("second"));

  s.labels[1] = 2;
  EXPECT_TRUE(db.put_shape(s));
  EXPECT_EQ(db.load_shape("tiny").labels[1], 2);
  EXPECT_EQ(db.find_shape("tiny")->id, id);  // updated in place, import order kept
  EXPECT_EQ(db.list_shapes().front().name, "tiny");
  EXPECT_FALSE(db.put_shape(s));

  s.component_names[0] = "renamed";  // not part of the content hash, but stored
  EXPECT_TRUE(db.put_shape(s));
  EXPECT_EQ(db.load_shape("tiny").component_names[0], "renamed");
  s.source_path = "elsewhere.obj";
  EXPECT_TRUE(db.put_shape(s));
  EXPECT_EQ(db.find_shape("tiny")->source_path, "elsewhere.obj");
  EXPECT_EQ(db.list_shapes().size(), 2u);
}

TEST(Database, PutShapeRejectsInconsistentShapes) {
  Database db = fresh_db();  // 3 labels
  Shape s = tiny_shape();
  s.labels.resize(3);
  EXPECT_THAT(error_of<InputError>([&] { db.put_shape(s); }),
              AllOf(HasSubstr("tiny"), HasSubstr("labels"), HasSubstr("3 entries for 2 faces")));
  s = tiny_shape();
  s.mesh.F(1, 2) = 4;
  EXPECT_THAT(error_of<InputError>([&] { db.put_shape(s); }),
              AllOf(HasSubstr("face 1"), HasSubstr("vertex index 4")));
  s = tiny_shape();
  s.labels[0] = 3;
  EXPECT_THAT(error_of<InputError>([&] { db.put_shape(s); }),
              AllOf(HasSubstr("face 0"), HasSubstr("label 3 out of range")));
  s = tiny_shape();
  s.mesh.V(3, 0) = -5e303;  // the shape a vertex beyond ±1e12 would poison
  EXPECT_THAT(error_of<InputError>([&] { db.put_shape(s); }),
              AllOf(HasSubstr("vertex 3"),
                    HasSubstr("coordinate -5e+303 is outside the accepted range [-1e12, 1e12]")));
  s = tiny_shape();
  s.mesh.V(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(error_of<InputError>([&] { db.put_shape(s); }),
              AllOf(HasSubstr("vertex 1"), HasSubstr("non-finite coordinate (nan)")));
  s = tiny_shape();
  s.components[1] = -2;
  EXPECT_THROW(db.put_shape(s), InputError);
  s = tiny_shape();
  s.name = "";
  EXPECT_THROW(db.put_shape(s), UsageError);
  EXPECT_TRUE(db.list_shapes().empty());
}

TEST(Database, LoadMissingShapeIsUsageError) {
  Database db = fresh_db();
  EXPECT_THAT(error_of<UsageError>([&] { db.load_shape("nope"); }),
              AllOf(HasSubstr("no shape named nope in"), HasSubstr("c.psdb")));
  EXPECT_THROW(db.remove_shape("nope"), UsageError);
}

TEST(Database, ResultsAreValidOnlyForTheirContentAndSettingsHash) {
  Database db = fresh_db();
  db.put_shape(tiny_shape());
  db.put_result("features", "tiny", "s1", "c1", std::string("\0\1\2", 3));
  EXPECT_EQ(db.get_result("features", "tiny", "s1", "c1"), std::string("\0\1\2", 3));
  EXPECT_FALSE(db.get_result("features", "tiny", "s1", "c2").has_value());  // content changed
  EXPECT_FALSE(db.get_result("features", "tiny", "s2", "c1").has_value());  // settings changed
  EXPECT_FALSE(db.get_result("graph", "tiny", "s1", "c1").has_value());
  db.put_result("features", "tiny", "s2", "c1", "new");  // replaces the (stage, shape) result
  EXPECT_FALSE(db.get_result("features", "tiny", "s1", "c1").has_value());
  EXPECT_EQ(db.get_result("features", "tiny", "s2", "c1"), "new");
  db.put_result("features", "", "s", "all", "");  // collection-wide, empty blob
  EXPECT_EQ(db.get_result("features", "", "s", "all"), "");
  db.put_result("graph", "tiny", "s", "c1", "g");

  db.clear_results("features");
  EXPECT_FALSE(db.get_result("features", "tiny", "s2", "c1").has_value());
  EXPECT_FALSE(db.get_result("features", "", "s", "all").has_value());
  EXPECT_EQ(db.get_result("graph", "tiny", "s", "c1"), "g");

  db.remove_shape("tiny");
  EXPECT_FALSE(db.find_shape("tiny").has_value());
  EXPECT_FALSE(db.get_result("graph", "tiny", "s", "c1").has_value());
}

TEST(Database, TransactionRollsBackEverythingOnException) {
  Database db = fresh_db();
  db.put_shape(tiny_shape("kept"));
  EXPECT_THROW(db.transaction([&] {
    db.put_shape(tiny_shape("lost"));
    db.put_result("features", "kept", "s", "c", "x");
    db.set_meta("family", "chairs");
    db.put_labels(numbered_labels(5));
    db.remove_shape("kept");
    throw std::runtime_error("boom");
  }),
               std::runtime_error);
  ASSERT_EQ(db.list_shapes().size(), 1u);
  EXPECT_EQ(db.list_shapes()[0].name, "kept");
  EXPECT_FALSE(db.get_result("features", "kept", "s", "c").has_value());
  EXPECT_FALSE(db.meta("family").has_value());
  EXPECT_EQ(db.labels().size(), 3);
  // The database is usable afterwards, and a committed transaction keeps its writes.
  db.transaction([&] { db.put_shape(tiny_shape("new")); });
  EXPECT_EQ(db.list_shapes().size(), 2u);
}

TEST(Database, NestedTransactionsJoinTheOuterOne) {
  Database db = fresh_db();
  EXPECT_THROW(db.transaction([&] {
    db.transaction([&] { db.put_shape(tiny_shape("inner")); });
    throw std::runtime_error("outer fails");
  }),
               std::runtime_error);
  EXPECT_TRUE(db.list_shapes().empty());  // the inner commit only joined the outer transaction

  db.transaction([&] {
    db.put_shape(tiny_shape("a"));
    try {
      db.transaction([&] {
        db.put_shape(tiny_shape("b"));
        throw std::runtime_error("inner fails");
      });
    } catch (const std::runtime_error&) {
    }
    db.put_shape(tiny_shape("c"));
  });
  const auto rows = db.list_shapes();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].name, "a");
  EXPECT_EQ(rows[1].name, "c");
}

TEST(Database, OtherSchemaVersionIsRejectedNamingBothVersions) {
  const auto dir = partsynth::testing::scratch_dir();
  const std::string file = (dir / "v2.psdb").string();
  raw_sql(file, "PRAGMA application_id=" + std::to_string(Database::k_application_id) +
                    "; PRAGMA user_version=2;"
                    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
                    "INSERT INTO meta VALUES('schema_version', '2');");
  const std::string before = read_bytes(file);
  EXPECT_THAT(
      error_of([&] { Database::open(file); }),
      AllOf(HasSubstr(file), HasSubstr("schema version 2, this partsynth reads version 1")));
  EXPECT_THAT(error_of([&] { Database::create_or_open(file); }), HasSubstr("schema version 2"));
  EXPECT_EQ(read_bytes(file), before);  // a rejected file is left alone

  // Without the application id, a meta table naming a version still identifies the file.
  const std::string file7 = (dir / "v7.psdb").string();
  raw_sql(file7,
          "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
          "INSERT INTO meta VALUES('schema_version', '7');");
  EXPECT_THAT(error_of([&] { Database::open(file7); }),
              HasSubstr("schema version 7, this partsynth reads version 1"));
}

TEST(Database, ForeignFilesAreNotPartsynthDatabases) {
  const auto dir = partsynth::testing::scratch_dir();
  const auto text = dir / "notes.psdb";
  std::ofstream(text) << "this is a text file, long enough to look like something: "
                      << std::string(600, 'x') << "\n";
  const std::string text_before = read_bytes(text);
  EXPECT_THAT(error_of([&] { Database::open(text); }),
              AllOf(HasSubstr(text.string()), HasSubstr("not a partsynth database")));
  EXPECT_THAT(error_of([&] { Database::create_or_open(text); }),
              HasSubstr("not a partsynth database"));
  EXPECT_EQ(read_bytes(text), text_before);

  const auto tiny_text = dir / "short.psdb";
  std::ofstream(tiny_text) << "hi\n";
  EXPECT_THAT(error_of([&] { Database::open(tiny_text); }), HasSubstr("not a partsynth database"));

  const auto other = dir / "other.sqlite";
  raw_sql(other.string(), "CREATE TABLE t(x); INSERT INTO t VALUES (1);");
  EXPECT_THAT(error_of([&] { Database::open(other); }),
              AllOf(HasSubstr(other.string()), HasSubstr("not a partsynth database")));
  EXPECT_THAT(error_of([&] { Database::create_or_open(other); }),
              HasSubstr("not a partsynth database"));
  EXPECT_EQ(raw_sql(other.string(), "PRAGMA journal_mode"), "delete");  // not switched to WAL
  // Another application's id, even with a meta table.
  const auto app = dir / "app.sqlite";
  raw_sql(app.string(),
          "PRAGMA application_id=1234; CREATE TABLE meta(key TEXT, value TEXT);"
          "INSERT INTO meta VALUES('schema_version', '1');");
  EXPECT_THAT(error_of([&] { Database::open(app); }), HasSubstr("not a partsynth database"));
}

TEST(Database, MissingFilesAndFolders) {
  const auto dir = partsynth::testing::scratch_dir();
  EXPECT_THAT(error_of([&] { Database::open(dir / "none.psdb"); }),
              AllOf(HasSubstr("none.psdb"), HasSubstr("cannot open")));
  EXPECT_FALSE(std::filesystem::exists(dir / "none.psdb"));
  EXPECT_THAT(error_of([&] { Database::create_or_open(dir / "no" / "such" / "c.psdb"); }),
              AllOf(HasSubstr("cannot create"), HasSubstr("does not exist")));
  EXPECT_THAT(error_of([&] { Database::open(dir); }), HasSubstr("cannot open"));
  // An empty file (e.g. made by touch) becomes a new database.
  std::ofstream(dir / "empty.psdb").close();
  Database db = Database::create_or_open(dir / "empty.psdb");
  EXPECT_EQ(db.meta("schema_version"), "1");
  EXPECT_EQ(raw_sql((dir / "empty.psdb").string(), "PRAGMA application_id"),
            std::to_string(Database::k_application_id));
}

TEST(Database, CorruptBlobsNameTheShapeAndColumn) {
  Database db = fresh_db();
  db.put_shape(tiny_shape("good"));
  db.put_shape(tiny_shape("bad"));
  const std::string file = db.path().string();
  raw_sql(file, "UPDATE shapes SET vertices = substr(vertices, 1, 40) WHERE name = 'bad'");
  EXPECT_THAT(error_of([&] { db.load_shape("bad"); }),
              AllOf(HasSubstr(file), HasSubstr("shape bad"), HasSubstr("vertices"),
                    HasSubstr("40 bytes, expected 96")));
  EXPECT_NO_THROW(db.load_shape("good"));
  EXPECT_THAT(error_of([&] { db.load_collection(); }), HasSubstr("shape bad"));

  db.put_shape(tiny_shape("bad2"));
  raw_sql(file, "UPDATE shapes SET labels = x'01000000' WHERE name = 'bad2'");
  EXPECT_THAT(error_of([&] { db.load_shape("bad2"); }),
              AllOf(HasSubstr("shape bad2"), HasSubstr("labels")));

  db.put_shape(tiny_shape("bad3"));
  raw_sql(file, "UPDATE shapes SET faces = zeroblob(24) WHERE name = 'bad3'");  // right size
  EXPECT_THAT(error_of([&] { db.load_shape("bad3"); }),
              AllOf(HasSubstr("shape bad3"), HasSubstr("content_hash")));

  db.put_shape(tiny_shape("bad4"));
  raw_sql(file, "UPDATE shapes SET component_names = '[\"a\",' WHERE name = 'bad4'");
  EXPECT_THAT(error_of([&] { db.load_shape("bad4"); }),
              AllOf(HasSubstr("shape bad4"), HasSubstr("component_names")));
}

TEST(Database, CorruptLabelIdsAreReported) {
  Database db = fresh_db();
  raw_sql(db.path().string(), "UPDATE labels SET id = 7 WHERE id = 1");
  EXPECT_THAT(error_of([&] { db.labels(); }), HasSubstr("labels"));
}

TEST(Database, PutLabelsReplacesAndValidates) {
  Database db = fresh_db();
  LabelSet l;
  l.names = {"a", "b"};  // no colors: palette
  db.put_labels(l);
  EXPECT_EQ(db.labels().names, l.names);
  EXPECT_EQ(db.labels().colors[1], palette_color(1));
  l.names = {"a", "a"};
  EXPECT_THROW(db.put_labels(l), UsageError);
  l.names = {""};
  EXPECT_THROW(db.put_labels(l), UsageError);
  EXPECT_EQ(db.labels().size(), 2);
}

TEST(Database, IsMovable) {
  Database a = fresh_db();
  a.put_shape(tiny_shape());
  Database b = std::move(a);
  EXPECT_EQ(b.list_shapes().size(), 1u);
  Database c = Database::create_or_open(b.path().parent_path() / "other.psdb");
  c = std::move(b);
  EXPECT_EQ(c.load_shape("tiny").num_faces(), 2);
}

TEST(Database, EmptyShapeRoundTrips) {
  Database db = fresh_db();
  Shape s;
  s.name = "empty";
  EXPECT_TRUE(db.put_shape(s));
  EXPECT_FALSE(db.put_shape(s));
  const Shape t = db.load_shape("empty");
  EXPECT_EQ(t.num_faces(), 0);
  EXPECT_EQ(t.mesh.num_vertices(), 0);
  EXPECT_TRUE(t.component_names.empty());
}

TEST(Database, TwoConnectionsSeeEachOthersCommits) {
  Database a = fresh_db();
  Database b = Database::open(a.path());
  a.put_shape(tiny_shape());
  EXPECT_EQ(b.list_shapes().size(), 1u);
  b.put_result("s", "tiny", "x", "y", "z");
  EXPECT_EQ(a.get_result("s", "tiny", "x", "y"), "z");
}

TEST(Database, ListShapeLabelsReadsLabelsAndComponentsWithoutTheMesh) {
  Database db = fresh_db();
  Shape a = tiny_shape("a"), b = tiny_shape("b");
  b.labels << 2, -1;
  b.components << 7, 3;
  db.put_shape(a);
  db.put_shape(b);
  const std::string file = db.path().string();
  // The mesh of "a" is unreadable (a wrong-size vertex blob): the labels-only read never decodes
  // it.
  raw_sql(file, "UPDATE shapes SET vertices = substr(vertices, 1, 40) WHERE name = 'a'");
  const auto all = db.list_shape_labels();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].row.name, "a");
  EXPECT_EQ(all[0].row.num_faces, 2);
  EXPECT_EQ(all[0].labels, a.labels);
  EXPECT_EQ(all[0].components, a.components);
  EXPECT_EQ(all[1].row.name, "b");
  EXPECT_EQ(all[1].row.id, db.find_shape("b")->id);
  EXPECT_EQ(all[1].labels, (Eigen::VectorXi(2) << 2, -1).finished());
  EXPECT_EQ(all[1].components, (Eigen::VectorXi(2) << 7, 3).finished());
  // A labels blob of the wrong size names the shape and the column.
  raw_sql(file, "UPDATE shapes SET labels = x'01000000' WHERE name = 'b'");
  EXPECT_THAT(error_of([&] { db.list_shape_labels(); }),
              AllOf(HasSubstr(file), HasSubstr("shape b"), HasSubstr("labels"),
                    HasSubstr("4 bytes, expected 8")));
}

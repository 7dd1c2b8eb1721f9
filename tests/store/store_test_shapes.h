#pragma once
// Shapes built in code for the store tests: a tiny hand-made shape and subdivided boxes.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>
#include <string>

#include "partsynth/core/collection.h"

namespace partsynth::store_testing {

/// Two triangles sharing an edge, with every field set to a value that would show a mix-up
/// (negative, non-integral and extreme coordinates: 1e-300, and 1e12, the largest magnitude a
/// shape may have (core/coordinate_range.h); an unlabeled face, odd component names).
inline Shape tiny_shape(const std::string& name = "tiny") {
  Shape s;
  s.name = name;
  s.source_path = "/data/chairs/" + name + ".obj";
  s.mesh.V.resize(4, 3);
  s.mesh.V << 0.0, -1.5, 2.25,  //
      1.0 / 3.0, 0.0, -0.0,     //
      1e-300, 1e12, 7.0,        //
      -4.0, 5.5, 0.125;
  s.mesh.F.resize(2, 3);
  s.mesh.F << 0, 1, 2,  //
      2, 1, 3;
  s.labels.resize(2);
  s.labels << 1, -1;
  s.components.resize(2);
  s.components << 0, 1;
  s.component_names = {"seat \"main\"", "leg\nback\\ü"};
  return s;
}

/// Label set with `n` labels named l0, l1, … (palette colors).
inline LabelSet numbered_labels(int n) {
  LabelSet l;
  for (int i = 0; i < n; ++i) {
    char name[16];  // (not "l" + std::to_string(i): GCC 12 -O3 warns falsely with -Wrestrict)
    std::snprintf(name, sizeof name, "l%d", i);
    l.add(name);
  }
  return l;
}

/// An axis-aligned box whose six sides are each an n by n grid of quads split into triangles
/// (12 n² faces, 6 (n+1)² vertices, seams not welded). Face labels and components are the side
/// (0..5) modulo `num_labels`; `seed` scales and shifts the box so shapes differ.
inline Shape subdivided_box(const std::string& name, int n, int seed, int num_labels = 4) {
  Shape s;
  s.name = name;
  s.source_path = "generated/" + name;
  const int per_side_v = (n + 1) * (n + 1), per_side_f = 2 * n * n;
  s.mesh.V.resize(6 * per_side_v, 3);
  s.mesh.F.resize(6 * per_side_f, 3);
  s.labels.resize(6 * per_side_f);
  s.components.resize(6 * per_side_f);
  const double scale = 1.0 + 0.01 * seed, shift = 0.001 * seed;
  for (int side = 0; side < 6; ++side) {
    const int axis = side / 2;
    const double sign = side % 2 ? 1.0 : -1.0;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        double p[3];
        p[axis] = sign;
        p[(axis + 1) % 3] = -1.0 + 2.0 * i / n;
        p[(axis + 2) % 3] = -1.0 + 2.0 * j / n;
        const int v = side * per_side_v + i * (n + 1) + j;
        for (int k = 0; k < 3; ++k) s.mesh.V(v, k) = scale * p[k] + shift * (k + 1);
      }
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const int a = side * per_side_v + i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
        const int f = side * per_side_f + 2 * (i * n + j);
        s.mesh.F.row(f) << a, c, b;
        s.mesh.F.row(f + 1) << b, c, d;
        s.labels[f] = s.labels[f + 1] = side % num_labels;
        s.components[f] = s.components[f + 1] = side;
      }
  }
  s.component_names = {"x-", "x+", "y-", "y+", "z-", "z+"};
  return s;
}

/// `count` subdivided boxes box000, box001, … with 12 n² faces each and `num_labels` labels.
inline Collection box_collection(int count, int n, int num_labels = 4) {
  Collection c;
  c.family = "boxes";
  c.labels = numbered_labels(num_labels);
  for (int i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "box%03d", i);
    c.shapes.push_back(subdivided_box(name, n, i, num_labels));
  }
  return c;
}

/// Run SQL on `file` through a separate raw connection (to tamper with a database or to
/// build foreign files); returns the first column of the first row of the last statement
/// as text ("" when none). Fails the test on an SQLite error.
inline std::string raw_sql(const std::string& file, const std::string& sql) {
  sqlite3* db = nullptr;
  std::string out;
  if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) {
    ADD_FAILURE() << "cannot open " << file << ": " << sqlite3_errmsg(db);
    sqlite3_close(db);
    return out;
  }
  sqlite3_busy_timeout(db, 10000);
  const char* tail = sql.c_str();
  while (tail && *tail) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, tail, -1, &st, &tail) != SQLITE_OK) {
      ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db);
      break;
    }
    if (!st) break;  // trailing whitespace
    out.clear();
    int rc;
    bool first_row = true;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW)
      if (first_row) {
        const auto* t = sqlite3_column_text(st, 0);
        out = t ? reinterpret_cast<const char*>(t) : "";
        first_row = false;
      }
    if (rc != SQLITE_DONE) ADD_FAILURE() << sql << ": " << sqlite3_errmsg(db);
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return out;
}

}  // namespace partsynth::store_testing

// Collections: the database (open / create, labels, shapes listed, read, added from arrays and
// removed), shapes as NumPy arrays, and importing a folder or manifest (thesis §4.2's input).
#include <filesystem>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "database_handle.h"
#include "long_call.h"
#include "partsynth/core/collection.h"
#include "partsynth/core/error.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/sample/generate.h"
#include "partsynth/store/import_collection.h"

namespace partsynth::python {
namespace {

namespace fs = std::filesystem;

/// A shape row as a dict (Database::ShapeRow).
py::dict row_dict(const Database::ShapeRow& r) {
  py::dict d;
  d["id"] = r.id;
  d["name"] = r.name;
  d["source_path"] = r.source_path;
  d["content_hash"] = r.content_hash;
  d["num_vertices"] = r.num_vertices;
  d["num_faces"] = r.num_faces;
  return d;
}

/// Every face unlabeled and no label names (`import --no-labels`).
void drop_labels(Collection& c) {
  c.labels = LabelSet();
  for (Shape& sh : c.shapes) sh.labels = Eigen::VectorXi::Constant(sh.num_faces(), -1);
}

py::dict import_files(const fs::path& source, const fs::path& database,
                      const std::optional<fs::path>& label_names, bool no_labels,
                      const py::object& progress) {
  if (no_labels && label_names) throw UsageError("no_labels and label_names exclude each other");
  ImportReport report;
  size_t shapes = 0;
  long faces = 0;
  std::vector<std::string> labels;
  run_long_call(progress, [&](ProgressRelay& relay) {
    ImportOptions opt;
    if (label_names) opt.label_names_csv = *label_names;
    // Everything is read and checked before the database is touched (as `partsynth import`).
    Collection c;
    {
      Progress counter("read", static_cast<long>(list_collection(source).size()), false);
      Watched w(relay, counter, "read", false);
      c = read_collection(source, opt, &counter);
    }
    relay.check_stop();
    if (no_labels) drop_labels(c);
    {
      Progress counter("import", static_cast<long>(c.shapes.size()), false);
      Watched w(relay, counter, "import", true);  // all or nothing: a stop leaves no change
      report = import_collection_file(database, c, &counter);
    }
    shapes = c.shapes.size();
    for (const Shape& s : c.shapes) faces += s.num_faces();
    labels = Database::open(database).labels().names;
  });
  py::dict d;
  d["database"] = database.string();
  d["shapes"] = shapes;
  d["faces"] = faces;
  d["written"] = report.written;
  d["skipped"] = report.skipped;
  d["labels"] = labels;
  return d;
}

bool add_shape(DatabaseHandle& h, const Shape& shape,
               const std::optional<std::vector<std::string>>& label_names) {
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(h.mutex);
  Collection c;
  c.shapes.push_back(shape);
  // Raw labels are named by label_names, else they are the database's label indices.
  if (label_names)
    c.labels.names = *label_names;
  else
    c.labels = h.db.labels();
  for (int i = static_cast<int>(c.labels.colors.size()); i < c.labels.size(); ++i)
    c.labels.colors.push_back(palette_color(i));
  ImportReport r;
  h.db.transaction([&] { r = import_collection(h.db, c); });
  return r.written == 1;
}

py::dict sample_collection(const std::string& family_text, const fs::path& database, int count,
                           std::uint64_t seed, int resolution, const py::object& progress) {
  std::string names;
  for (sample::Family f : sample::all_families())
    names += (names.empty() ? "" : ", ") + sample::family_name(f);
  const std::optional<sample::Family> family = sample::parse_family(family_text);
  if (!family) throw UsageError("unknown family '" + family_text + "' (expected " + names + ")");
  sample::SampleOptions o;
  o.count = count;
  o.seed = seed;
  o.resolution = resolution;
  ImportReport report;
  size_t shapes = 0;
  run_long_call(progress, [&](ProgressRelay& relay) {
    const Collection c = sample::generate_collection(*family, o);
    shapes = c.shapes.size();
    Progress counter("import", static_cast<long>(c.shapes.size()), false);
    Watched w(relay, counter, "import", true);
    report = import_collection_file(database, c, &counter);
  });
  py::dict d;
  d["database"] = database.string();
  d["shapes"] = shapes;
  d["written"] = report.written;
  d["skipped"] = report.skipped;
  return d;
}

}  // namespace

void bind_collection(py::module_& m) {
  py::class_<Shape, std::shared_ptr<Shape>>(m, "Shape", R"doc(
A shape of a collection: a triangle mesh with per-face labels and components.

Arrays are read-only NumPy views into the shape (no copy): ``V`` is #V×3 float64, ``F`` #F×3
int32 (both Fortran-ordered: partsynth stores Eigen column-major matrices), ``labels`` and
``components`` #F int32. ``labels`` index the collection's label names (``Database.labels``),
−1 = unlabeled. Make a writable copy with ``numpy.array(shape.V)``.
)doc")
      .def(py::init([](py::handle V, py::handle F, py::handle labels, py::handle components,
                       const std::string& name) {
             return std::make_shared<Shape>(shape_from_arrays(name, V, F, labels, components));
           }),
           py::arg("V"), py::arg("F"), py::arg("labels") = py::none(),
           py::arg("components") = py::none(), py::arg("name") = "shape",
           R"doc(Build a shape from V (n×3 numbers), F (m×3 int32 or int64 vertex indices) and
optional per-face labels / components. The arrays are copied once into the C++ layout and
checked like a mesh file: a NaN or infinite coordinate, a coordinate beyond ±1e12, an index out
of range or a label below −1 raises InputError with the mesh readers' message
("NAME: vertex 3: non-finite coordinate (nan)").)doc")
      .def_readonly("name", &Shape::name, "Unique name within the collection.")
      .def_readonly("source_path", &Shape::source_path, "File it was read from ('' when none).")
      .def_readonly("component_names", &Shape::component_names, "Optional name per component id.")
      .def_property_readonly(
          "V", [](py::object self) { return matrix_view(self.cast<Shape&>().mesh.V, self); },
          "#V×3 float64 vertex positions (read-only view).")
      .def_property_readonly(
          "F", [](py::object self) { return matrix_view(self.cast<Shape&>().mesh.F, self); },
          "#F×3 int32 vertex indices, counter-clockwise seen from outside (read-only view).")
      .def_property_readonly(
          "labels",
          [](py::object self) { return matrix_view(self.cast<Shape&>().labels, self, true); },
          "#F int32 label index per face, −1 = unlabeled (read-only view).")
      .def_property_readonly(
          "components",
          [](py::object self) { return matrix_view(self.cast<Shape&>().components, self, true); },
          "#F int32 source component (object / group / connected mesh) per face (read-only view).")
      .def_property_readonly("num_faces", &Shape::num_faces, "Number of faces.")
      .def_property_readonly(
          "num_vertices", [](const Shape& s) { return s.mesh.num_vertices(); },
          "Number of vertices.")
      .def("__repr__", [](const Shape& s) {
        return "<partsynth.Shape '" + s.name + "': " + std::to_string(s.mesh.num_vertices()) +
               " vertices, " + std::to_string(s.num_faces()) + " faces>";
      });

  py::class_<DatabaseHandle, DatabasePtr>(m, "Database", R"doc(
A collection database (.psdb, SQLite): the label set, the shapes and cached stage results.

Open one with :func:`open` or :func:`create`. Methods that run a stage (features, segment,
coanalyze, analyze) release the GIL; the object itself serializes calls (a C++ Database is not
thread-safe).
)doc")
      .def_property_readonly(
          "path", [](DatabaseHandle& h) { return h.db.path(); }, "The database file.")
      .def_property_readonly(
          "labels",
          [](DatabaseHandle& h) {
            DbLock lock(h);
            return h.db.labels().names;
          },
          "The collection's label names: label i of a shape's labels array is labels[i].")
      .def_property_readonly(
          "label_colors",
          [](DatabaseHandle& h) {
            DbLock lock(h);
            const LabelSet l = h.db.labels();
            py::array_t<float> a({static_cast<py::ssize_t>(l.size()), py::ssize_t{3}});
            auto w = a.mutable_unchecked<2>();
            for (int i = 0; i < l.size(); ++i)
              for (int k = 0; k < 3; ++k)
                w(i, k) = l.colors[static_cast<size_t>(i)][static_cast<size_t>(k)];
            return a;
          },
          "#labels×3 float32 RGB colors in [0, 1].")
      .def(
          "set_labels",
          [](DatabaseHandle& h, const std::vector<std::string>& names) {
            DbLock lock(h);
            LabelSet l;
            l.names = names;
            h.db.put_labels(l);
          },
          py::arg("names"),
          "Replace the label set (names non-empty and distinct; colors from the palette). "
          "Raises UsageError otherwise.")
      .def(
          "meta",
          [](DatabaseHandle& h, const std::string& key) {
            DbLock lock(h);
            return h.db.meta(key);
          },
          py::arg("key"), "Metadata value for key (e.g. 'family'), or None.")
      .def(
          "set_meta",
          [](DatabaseHandle& h, const std::string& key, const std::string& value) {
            DbLock lock(h);
            h.db.set_meta(key, value);
          },
          py::arg("key"), py::arg("value"), "Set metadata key to value.")
      .def(
          "shapes",
          [](DatabaseHandle& h) {
            DbLock lock(h);
            py::list out;
            for (const auto& r : h.db.list_shapes()) out.append(row_dict(r));
            return out;
          },
          "Every shape's row (id, name, source_path, content_hash, num_vertices, num_faces), "
          "in import order, without geometry.")
      .def(
          "shape_names",
          [](DatabaseHandle& h) {
            DbLock lock(h);
            std::vector<std::string> names;
            for (const auto& r : h.db.list_shapes()) names.push_back(r.name);
            return names;
          },
          "The shape names in import order.")
      .def("__len__",
           [](DatabaseHandle& h) {
             DbLock lock(h);
             return h.db.list_shapes().size();
           })
      .def("__contains__",
           [](DatabaseHandle& h, const std::string& name) {
             DbLock lock(h);
             return h.db.find_shape(name).has_value();
           })
      .def(
          "load_shape",
          [](DatabaseHandle& h, const std::string& name) {
            std::shared_ptr<Shape> s;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> lock(h.mutex);
              s = std::make_shared<Shape>(h.db.load_shape(name));
            }
            return s;
          },
          py::arg("name"),
          "The shape called name (mesh, labels, components). Raises UsageError when there is "
          "none, StoreError when its stored data is corrupt.")
      .def("add_shape", &add_shape, py::arg("shape"), py::arg("label_names") = py::none(),
           R"doc(Insert the shape, or update the one with the same name; False when the stored copy
is identical. Labels are the database's label indices, or, with label_names, indices into
label_names (merged into the database's labels by name, new names appended). One transaction.
Raises InputError for a bad name or a label out of range (the import's messages).)doc")
      .def(
          "add_shape",
          [](DatabaseHandle& h, const std::string& name, py::handle V, py::handle F,
             py::handle labels, py::handle components,
             const std::optional<std::vector<std::string>>& label_names) {
            return add_shape(h, shape_from_arrays(name, V, F, labels, components), label_names);
          },
          py::arg("name"), py::arg("V"), py::arg("F"), py::arg("labels") = py::none(),
          py::arg("components") = py::none(), py::arg("label_names") = py::none(),
          "add_shape(Shape(V, F, labels, components, name), label_names): a shape from arrays, "
          "checked like a mesh file (see Shape).")
      .def(
          "remove_shape",
          [](DatabaseHandle& h, const std::string& name) {
            DbLock lock(h);
            h.db.remove_shape(name);
          },
          py::arg("name"),
          "Remove the shape and its stage results. Raises UsageError when missing.")
      .def("__repr__", [](DatabaseHandle& h) {
        DbLock lock(h);
        return "<partsynth.Database '" + h.db.path().string() +
               "': " + std::to_string(h.db.list_shapes().size()) + " shapes>";
      });

  m.def(
      "open",
      [](const fs::path& path) { return std::make_shared<DatabaseHandle>(Database::open(path)); },
      py::arg("path"),
      "Open an existing collection database. Raises StoreError when it is missing, not a "
      "partsynth database or of another schema version (the file is never modified).");
  m.def(
      "create",
      [](const fs::path& path) {
        return std::make_shared<DatabaseHandle>(Database::create_or_open(path));
      },
      py::arg("path"),
      "Create an empty collection database at path, or open it when it exists (as open()).");
  m.def("sample", &sample_collection, py::arg("family"), py::arg("database"),
        py::arg("count") = sample::SampleOptions().count,
        py::arg("seed") = sample::SampleOptions().seed,
        py::arg("resolution") = sample::SampleOptions().resolution,
        py::arg("progress") = py::none(),
        R"doc(Generate a built-in sample collection (chairs, vases, candelabra, airplanes;
docs/SAMPLE.md) straight into the database file, labeled (as `partsynth sample` + `import`, but
without the mesh files in between: coordinates are not rounded to text). count = -1: the family's
default. Returns {database, shapes, written, skipped}.)doc");
  m.def("import_collection", &import_files, py::arg("source"), py::arg("database"),
        py::arg("label_names") = py::none(), py::arg("no_labels") = false,
        py::arg("progress") = py::none(),
        R"doc(Import a collection folder (shapes/ + gt/, or meshes with .seg beside them) or a
JSON manifest into the database file, as `partsynth import SOURCE -o DATABASE`: every file is read
and checked first, then the database is written all or nothing (a new file appears only when
complete). label_names: CSV shape,label,name naming each shape's raw labels. no_labels: import
every face unlabeled (for coanalyze). progress(stage, done, total) is called as shapes are read
("read") and written ("import"). Returns {database, shapes, faces, written, skipped, labels}.
Raises InputError naming the file and element for bad input.)doc");
}

}  // namespace partsynth::python

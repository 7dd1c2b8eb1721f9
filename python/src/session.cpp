// Exploration and synthesis sessions (thesis §4.4–4.5): every method is one step of a synthesis
// script (docs/SCRIPT.md), parsed and run by the same ScriptRunner as `partsynth synth --script`
// and the viewer's server, so a Python session and a script replay run the same code.
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "database_handle.h"
#include "partsynth/core/error.h"
#include "partsynth/core/up_axis.h"
#include "partsynth/explore/explore_json.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/synth/export_session_shape.h"
#include "partsynth/synth/synth_script.h"

namespace partsynth::python {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

/// The Python Session object.
class SessionHandle {
 public:
  explicit SessionHandle(std::shared_ptr<const CollectionContext> ctx)
      : ctx_(std::move(ctx)), session_(ctx_), runner_(session_, k_file) {}

  /// Run one step object (validated as a script step): its result; notices in last_notices().
  py::object step(json step) {
    StepReport report;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      const ScriptStep parsed = parse_step(step, next_index_, k_file);
      ++next_index_;
      report = runner_.run_step(parsed);
      // An export step writes now (a script writes its exports at the end, after every step).
      for (const auto& [path, shape] : runner_.take_exports())
        export_session_shape(path, shape, *ctx_);
      notices_ = report.notices;
    }
    return to_python(report.result);
  }

  /// Replay a whole script (its own step numbering and best-fit memory) as `synth --script`:
  /// exports written only when every step succeeded. Returns the step reports.
  py::object run_script(const Script& script, const fs::path& base_dir) {
    ScriptRun run;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(mutex_);
      run = partsynth::run_script(session_, script, base_dir);
      write_exports(run, *ctx_);
    }
    json steps = json::array();
    for (const StepReport& r : run.steps) steps.push_back(step_report_to_json(r));
    return to_python(steps);
  }

  void export_shape(const fs::path& path) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    export_session_shape(path, session_.shape(), *ctx_);
  }

  /// Mesh, labels, parts and provenance of the current shape as read-only views (no copy).
  py::dict result() {
    std::shared_ptr<const SessionGeometry> g;
    std::vector<std::string> sources, part_names;
    std::vector<int> part_labels;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const SessionShape& s = session_.shape();
      g = s.geometry;
      for (const Shape& sh : ctx_->shapes) sources.push_back(sh.name);
      for (int p = 0; p < s.num_parts(); ++p) {
        part_labels.push_back(s.graph.parts[static_cast<size_t>(p)].label);
      }
      part_names = session_shape_to_shape(s, *ctx_).component_names;
    }
    const py::capsule owner = keep_alive(g);
    py::dict d;
    d["V"] = matrix_view(g->mesh.V, owner);
    d["F"] = matrix_view(g->mesh.F, owner);
    d["labels"] = matrix_view(g->labels, owner, true);
    d["part"] = matrix_view(g->part_of_face, owner, true);
    static_assert(sizeof(FaceSource) == 3 * sizeof(int), "FaceSource is three ints");
    py::array prov = py::array_t<int>(
        {static_cast<py::ssize_t>(g->provenance.size()), py::ssize_t{3}},
        {static_cast<py::ssize_t>(sizeof(FaceSource)), static_cast<py::ssize_t>(sizeof(int))},
        &g->provenance.data()->shape, owner);
    py::detail::array_proxy(prov.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    d["provenance"] = prov;
    d["label_names"] = ctx_->labels.names;
    d["source_shapes"] = sources;
    d["part_labels"] = part_labels;
    d["part_names"] = part_names;
    return d;
  }

  py::object state() {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto& sel = session_.selection();
    return to_python(session_shape_to_json(session_.shape(), *ctx_, sel ? &*sel : nullptr));
  }

  const CollectionContext& context() const { return *ctx_; }
  Session& session() { return session_; }
  const std::vector<std::string>& last_notices() const { return notices_; }
  std::mutex& mutex() { return mutex_; }

 private:
  static constexpr const char* k_file = "session";
  std::shared_ptr<const CollectionContext> ctx_;
  Session session_;
  ScriptRunner runner_;
  int next_index_ = 0;
  std::vector<std::string> notices_;
  std::mutex mutex_;
};

std::shared_ptr<SessionHandle> open_session(DatabaseHandle& h, const std::string& up) {
  SpatialFeatureOptions features;
  features.up = parse_up_axis(up);
  std::shared_ptr<const CollectionContext> ctx;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(h.mutex);
    ctx = std::make_shared<const CollectionContext>(load_collection_context(h.db, features));
  }
  return std::make_shared<SessionHandle>(std::move(ctx));
}

/// {"op": op} plus the keyword arguments that are not None.
json make_step(const std::string& op,
               std::initializer_list<std::pair<const char*, py::object>> args) {
  json j = {{"op", op}};
  for (const auto& [k, v] : args)
    if (!v.is_none()) j[k] = to_json(v);
  return j;
}

/// An edge argument: "P:Q", [P, Q] or (P, Q).
py::object edge_arg(const py::object& p, const py::object& q) {
  if (q.is_none()) return p;
  return py::make_tuple(p, q);
}

}  // namespace

void bind_session(py::module_& m) {
  auto db = py::reinterpret_borrow<py::class_<DatabaseHandle, DatabasePtr>>(m.attr("Database"));
  db.def("session", &open_session, py::arg("up") = "y",
         R"doc(An exploration session (thesis §4.4, §5.3) on the analyzed collection: a working
copy of one shape, edited step by step with undo / redo, exchanging parts with the collection's
shapes (§4.5). up: the axis the database was analyzed with. Raises UsageError when the database
is not analyzed (or stale).)doc");

  using S = SessionHandle;
  using O = py::object;
  const auto none = py::none();
  py::class_<S, std::shared_ptr<S>>(m, "Session", R"doc(
An exploration session. Every method is one step of a synthesis script (docs/SCRIPT.md), run by
the engine code `partsynth synth --script` and the viewer use, and returns that step's result as
plain Python objects (dicts, lists, numbers). Part arguments are a part index, a label name
("legs": the lowest-index part with that label) or "last"; an edge is two parts (P, Q) where P
moves and is what exchange() replaces. A step that cannot be applied raises UsageError
"session: step N (op): problem" and changes nothing.
)doc")
      .def(
          "select_shape",
          [](S& s, O shape, O first_with_labels, O without_labels) {
            return s.step(make_step("select_shape", {{"shape", shape},
                                                     {"first_with_labels", first_with_labels},
                                                     {"without_labels", without_labels}}));
          },
          py::arg("shape") = none, py::arg("first_with_labels") = none,
          py::arg("without_labels") = none,
          "Start over from a working copy of the shape called `shape`, or of the first shape "
          "(database order) with all of first_with_labels and none of without_labels.")
      .def(
          "select_edge",
          [](S& s, O p, O q) {
            return s.step(make_step("select_edge", {{"edge", edge_arg(p, q)}}));
          },
          py::arg("p"), py::arg("q") = none,
          "Select the adjacency edge between parts p and q (or p = 'P:Q'); p moves.")
      .def(
          "set_parameters",
          [](S& s, O values, O delta, O range_fraction) {
            return s.step(make_step(
                "set_parameters",
                {{"values", values}, {"delta", delta}, {"range_fraction", range_fraction}}));
          },
          py::arg("values") = none, py::arg("delta") = none, py::arg("range_fraction") = none,
          "Slider edit of the selected edge (eq. 4.7–4.9): one of values (absolute scores), "
          "delta (a change) or range_fraction (0 = min, 1 = max of the relation's range); "
          "clamped to the range, propagated to symmetric edges.")
      .def(
          "gizmo",
          [](S& s, O translate, O rotate, O scale, O matrix) {
            return s.step(make_step("gizmo", {{"translate", translate},
                                              {"rotate", rotate},
                                              {"scale", scale},
                                              {"matrix", matrix}}));
          },
          py::arg("translate") = none, py::arg("rotate") = none, py::arg("scale") = none,
          py::arg("matrix") = none,
          "Manipulator edit of the moving part's OBB: translate [x, y, z], rotate "
          "{'axis': [x, y, z], 'degrees': a}, scale s, or matrix (16 numbers, column-major).")
      .def(
          "best_fit",
          [](S& s, bool all_relations, double omega, int k, bool exclude_self) {
            return s.step(make_step("best_fit", {{"all_relations", py::bool_(all_relations)},
                                                 {"omega", py::float_(omega)},
                                                 {"k", py::int_(k)},
                                                 {"exclude_self", py::bool_(exclude_self)}}));
          },
          py::arg("all_relations") = false, py::arg("omega") = BestFitOptions().omega,
          py::arg("k") = BestFitOptions().k, py::arg("exclude_self") = false,
          "Best fits for the current parameters: the best edges of the selected relation "
          "(eq. 4.10) or, with all_relations, the best shapes over every relation with the "
          "part-count weight omega (eq. 4.11–4.13). A list of {rank, shape, name, distance, …}; "
          "remembered for exchange(best_fit=rank).")
      .def(
          "copy_part",
          [](S& s, O part, O to, O translate, O rotate, O scale, O label) {
            return s.step(make_step("copy_part", {{"part", part},
                                                  {"to", to},
                                                  {"translate", translate},
                                                  {"rotate", rotate},
                                                  {"scale", scale},
                                                  {"label", label}}));
          },
          py::arg("part"), py::arg("to"), py::arg("translate") = none, py::arg("rotate") = none,
          py::arg("scale") = none, py::arg("label") = none,
          "Copy part, moved like gizmo(), as a new part adjacent to `to` (§4.4.2); label makes "
          "it a proxy with another label (Figure 4.8).")
      .def(
          "relabel_part",
          [](S& s, O part, O label) {
            return s.step(make_step("relabel_part", {{"part", part}, {"label", label}}));
          },
          py::arg("part"), py::arg("label"), "Give a copied part another label.")
      .def(
          "delete_edge",
          [](S& s, O p, O q) {
            return s.step(make_step("delete_edge", {{"edge", edge_arg(p, q)}}));
          },
          py::arg("p") = none, py::arg("q") = none,
          "Delete an adjacency edge (default: the selected one) within the relation's "
          "[A_min, A_max]; a part left without edges is removed.")
      .def(
          "delete_part",
          [](S& s, O part) {
            return s.step(make_step("delete_part", {{"part", part}}));
          },
          py::arg("part"), "Delete a part with all its edges.")
      .def(
          "exchange",
          [](S& s, O shape, O best_fit, O donor_edge, O replace_symmetric, O scale) {
            return s.step(make_step("exchange", {{"shape", shape},
                                                 {"best_fit", best_fit},
                                                 {"donor_edge", donor_edge},
                                                 {"replace_symmetric", replace_symmetric},
                                                 {"scale", scale}}));
          },
          py::arg("shape") = none, py::arg("best_fit") = none, py::arg("donor_edge") = none,
          py::arg("replace_symmetric") = none, py::arg("scale") = none,
          "Replace the moving part P (and the parts symmetric to it) by the donor's part with "
          "P's label, aligned on the contact with a part labeled like Q (§4.5). Donor: shape "
          "name, or best_fit rank of the last best_fit(). scale: 'auto', 'anchor', 'contact', "
          "'none'. Returns the quality of every placement.")
      .def(
          "undo",
          [](S& s, int count) {
            return s.step(make_step("undo", {{"count", py::int_(count)}}));
          },
          py::arg("count") = 1, "Step back in the history.")
      .def(
          "redo",
          [](S& s, int count) {
            return s.step(make_step("redo", {{"count", py::int_(count)}}));
          },
          py::arg("count") = 1, "Step forward in the history.")
      .def(
          "step", [](S& s, O step) { return s.step(to_json(step)); }, py::arg("step"),
          "Run one script step given as a dict ({'op': ..., ...}, docs/SCRIPT.md).")
      .def(
          "run_script",
          [](S& s, O script, const fs::path& base_dir) {
            Script parsed;
            if (py::isinstance<py::str>(script) || py::hasattr(script, "__fspath__"))
              parsed = load_script(script.cast<fs::path>());
            else
              parsed = parse_script(to_json(script).dump(), "<script>");
            return s.run_script(parsed, base_dir);
          },
          py::arg("script"), py::arg("base_dir") = fs::path("."),
          "Replay a synthesis script (a file path, or the steps as a list / {'steps': [...]}) "
          "as `partsynth synth --script`: validated first, export steps written (relative to "
          "base_dir) only when every step succeeded. Returns the step reports of `synth --json`.")
      .def("export", &S::export_shape, py::arg("path"),
           "Write the current shape to .obj, .ply or .glb with part labels and per-face "
           "provenance (docs/SCRIPT.md 'Output'), atomically.")
      .def("result", &S::result,
           R"doc(The current shape as arrays, without copies: V (#V×3 float64), F
(#F×3 int32), labels (#F, indices into label_names), part (#F part index, −1 = in no part),
provenance (#F×3 int32: source shape index into source_shapes, source part, source face), plus
label_names, source_shapes, part_labels and part_names.)doc")
      .def("state", &S::state,
           "The session shape without its mesh: parts (label, origin, OBBs), edges "
           "(relation, parameters, range, features, contact), symmetry, the selection.")
      .def_property_readonly(
          "has_shape",
          [](S& s) {
            std::lock_guard<std::mutex> l(s.mutex());
            return s.session().has_shape();
          },
          "True once a shape is selected.")
      .def_property_readonly(
          "can_undo",
          [](S& s) {
            std::lock_guard<std::mutex> l(s.mutex());
            return s.session().can_undo();
          },
          "True when undo() has a state to go back to.")
      .def_property_readonly(
          "can_redo",
          [](S& s) {
            std::lock_guard<std::mutex> l(s.mutex());
            return s.session().can_redo();
          },
          "True when redo() has a state to go forward to.")
      .def_property_readonly(
          "history_size",
          [](S& s) {
            std::lock_guard<std::mutex> l(s.mutex());
            return s.session().history_size();
          },
          "States in the history.")
      .def_property_readonly("last_notices", &S::last_notices,
                             "Notices of the last step (clamped values, skipped rotations, …).")
      .def_property_readonly(
          "labels", [](S& s) { return s.context().labels.names; }, "The collection's label names.")
      .def_property_readonly(
          "shape_names",
          [](S& s) {
            std::vector<std::string> n;
            for (const Shape& sh : s.context().shapes) n.push_back(sh.name);
            return n;
          },
          "The collection's (analyzed) shape names, in index order.");
}

}  // namespace partsynth::python

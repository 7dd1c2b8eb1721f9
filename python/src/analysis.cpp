// The parameterization stage (thesis §4.3): analyze a database, and its relations as Python
// objects with NumPy arrays (Tables B.1–B.3: features, variances, kept mask, PCs, scores).
#include <memory>

#include <pybind11/stl.h>

#include "arrays.h"
#include "database_handle.h"
#include "long_call.h"
#include "options.h"
#include "partsynth/core/error.h"
#include "partsynth/param/analyze_database.h"
#include "partsynth/param/relation_json.h"

namespace partsynth::python {
namespace {

/// A relation with the names of its labels (the Python Relation object).
struct NamedRelation {
  Relation relation;
  std::string label_a, label_b;
  std::string name() const { return label_a + "-" + label_b; }
};

py::dict analyze(DatabaseHandle& h, const std::string& up, double gap, double min_variance,
                 bool raw, bool symmetry, const py::object& progress) {
  const AnalysisOptions o = analysis_options(
      py::dict(py::arg("up") = up, py::arg("gap") = gap, py::arg("min_variance") = min_variance,
               py::arg("raw") = raw, py::arg("symmetry") = symmetry));
  AnalyzeReport report;
  long parts = 0, edges = 0;
  std::vector<std::string> relations;
  run_long_call(progress, [&](ProgressRelay& relay) {
    std::lock_guard<std::mutex> lock(h.mutex);
    {
      Progress counter("analyze", static_cast<long>(h.db.list_shapes().size()), false);
      Watched w(relay, counter, "analyze", false);
      report = analyze_database(h.db, o, &counter);
    }
    const CollectionAnalysis a = load_analysis(h.db);
    const LabelSet labels = h.db.labels();
    for (const auto& g : a.graphs)
      parts += static_cast<long>(g.parts.size()), edges += static_cast<long>(g.adjacency.size());
    for (const Relation& r : a.relations)
      relations.push_back(labels.names.at(r.label_a) + "-" + labels.names.at(r.label_b));
  });
  py::dict d;
  d["computed"] = report.computed;
  d["reused"] = report.reused;
  d["parts"] = parts;
  d["adjacency_edges"] = edges;
  d["relations"] = relations;
  d["notes"] = report.notes;
  return d;
}

std::vector<NamedRelation> relations(DatabaseHandle& h) {
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(h.mutex);
  const CollectionAnalysis a = load_analysis(h.db);
  const LabelSet labels = h.db.labels();
  std::vector<NamedRelation> out;
  for (const Relation& r : a.relations)
    out.push_back({r, labels.names.at(r.label_a), labels.names.at(r.label_b)});
  return out;
}

/// Per-edge integer column of a relation (shape, edge, p, q).
py::array edge_column(const Relation& r, int RelationEdge::*member) {
  py::array_t<int> a(static_cast<py::ssize_t>(r.edges.size()));
  int* out = a.mutable_data();
  for (size_t i = 0; i < r.edges.size(); ++i) out[i] = r.edges[i].*member;
  return a;
}

py::array bool4(const std::array<bool, 4>& b) {
  py::array_t<bool> a(4);
  for (int i = 0; i < 4; ++i) a.mutable_data()[i] = b[static_cast<size_t>(i)];
  return a;
}

}  // namespace

void bind_analysis(py::module_& m) {
  auto db = py::reinterpret_borrow<py::class_<DatabaseHandle, DatabasePtr>>(m.attr("Database"));
  db.def("analyze", &analyze, py::arg("up") = "y", py::arg("gap") = GraphOptions().gap_fraction,
         py::arg("min_variance") = RelationOptions().min_variance, py::arg("raw") = false,
         py::arg("symmetry") = true, py::arg("progress") = py::none(),
         R"doc(The parameterization (thesis §4.3), as `partsynth analyze`: part graphs, contacts,
symmetries, spatial features and the relations' PCA, stored in the database (graphs cached by
content hash). gap: parts closer than this fraction of the diagonal are adjacent; min_variance:
features with a smaller variance are dropped; raw: PCA on the raw covariance; symmetry=False
skips symmetry detection. Returns {computed, reused, parts, adjacency_edges, relations, notes}.)doc");
  db.def("relations", &relations,
         "The relations of the analyzed collection (a list of Relation, sorted by label pair). "
         "Raises UsageError when the database is not analyzed or stale.");

  m.attr("spatial_feature_names") = std::vector<std::string>{"d_y", "d_xz", "theta", "s"};
  py::class_<NamedRelation>(m, "Relation", R"doc(
A relation R_lk between two labels (thesis §4.3.3) with its PCA and the scores of all its edges.
Feature axes are spatial_feature_names (d_y, d_xz, θ, s; thesis §4.3.2). Arrays are NumPy.
)doc")
      .def_property_readonly("name", &NamedRelation::name, "'LABEL_A-LABEL_B'.")
      .def_readonly("label_a", &NamedRelation::label_a, "Name of the first label (smaller index).")
      .def_readonly("label_b", &NamedRelation::label_b, "Name of the second label.")
      .def_property_readonly(
          "mode",
          [](const NamedRelation& r) { return std::string(parameter_mode_name(r.relation.mode)); },
          "How the parameters are derived: none, one_feature, one_pc, two_pcs, two_features.")
      .def_property_readonly(
          "num_params", [](const NamedRelation& r) { return r.relation.num_params; },
          "Exploration parameters: 0, 1 or 2.")
      .def_property_readonly(
          "standardized", [](const NamedRelation& r) { return r.relation.standardized; },
          "PCA of the correlation matrix (True) or of the raw covariance.")
      .def_property_readonly(
          "note", [](const NamedRelation& r) { return r.relation.note; },
          "Why the relation is not explorable, or other fallbacks taken.")
      .def_property_readonly(
          "features",
          [](const NamedRelation& r) {
            py::array_t<double> a(
                {static_cast<py::ssize_t>(r.relation.edges.size()), py::ssize_t{4}});
            auto w = a.mutable_unchecked<2>();
            for (size_t i = 0; i < r.relation.edges.size(); ++i)
              for (int k = 0; k < 4; ++k)
                w(static_cast<py::ssize_t>(i), k) = r.relation.edges[i].x[k];
            return a;
          },
          "#edges×4 feature vectors x = (d_y, d_xz, θ, s) of the edges (thesis §4.3.2).")
      .def_property_readonly(
          "scores", [](const NamedRelation& r) { return matrix_copy(r.relation.scores); },
          "#edges×num_params parameters y of every edge (eq. 4.6).")
      .def_property_readonly(
          "edge_shapes",
          [](const NamedRelation& r) { return edge_column(r.relation, &RelationEdge::shape); },
          "#edges: the collection shape index of each edge.")
      .def_property_readonly(
          "edge_indices",
          [](const NamedRelation& r) { return edge_column(r.relation, &RelationEdge::edge); },
          "#edges: the adjacency edge index in that shape's graph.")
      .def_property_readonly(
          "edge_parts",
          [](const NamedRelation& r) {
            py::array_t<int> a({static_cast<py::ssize_t>(r.relation.edges.size()), py::ssize_t{2}});
            auto w = a.mutable_unchecked<2>();
            for (size_t i = 0; i < r.relation.edges.size(); ++i)
              w(static_cast<py::ssize_t>(i), 0) = r.relation.edges[i].part_p,
                                             w(static_cast<py::ssize_t>(i), 1) =
                                                 r.relation.edges[i].part_q;
            return a;
          },
          "#edges×2 parts (p, q) of each edge; p carries label_a.")
      .def_property_readonly(
          "mean", [](const NamedRelation& r) { return vector_copy(r.relation.mean); },
          "Mean feature vector (4,).")
      .def_property_readonly(
          "variance", [](const NamedRelation& r) { return vector_copy(r.relation.variance); },
          "Per-feature variance (4,), n−1 (Table B.2).")
      .def_property_readonly(
          "covariance", [](const NamedRelation& r) { return matrix_copy(r.relation.covariance); },
          "4×4 covariance, n−1 (Table B.1).")
      .def_property_readonly(
          "kept", [](const NamedRelation& r) { return bool4(r.relation.kept); },
          "(4,) bool: features with variance ≥ min_variance.")
      .def_property_readonly(
          "pc_variances",
          [](const NamedRelation& r) {
            return vector_copy(Eigen::Map<const Eigen::VectorXd>(
                r.relation.pc_variances.data(),
                static_cast<Eigen::Index>(r.relation.pc_variances.size())));
          },
          "Eigenvalues over the kept features, descending (Table B.3).")
      .def_property_readonly(
          "pc_directions",
          [](const NamedRelation& r) { return matrix_copy(r.relation.pc_directions); },
          "4×m eigenvectors in the (standardized) kept-feature space.")
      .def_property_readonly(
          "coefficients",
          [](const NamedRelation& r) { return matrix_copy(r.relation.coefficients); },
          "4×num_params: Δx = coefficients · Δy (eq. 4.7).")
      .def_property_readonly(
          "projection", [](const NamedRelation& r) { return matrix_copy(r.relation.projection); },
          "4×num_params: y = projectionᵀ (x − mean) (eq. 4.6).")
      .def_property_readonly(
          "feature_range",
          [](const NamedRelation& r) {
            return py::make_tuple(vector_copy(r.relation.feature_min),
                                  vector_copy(r.relation.feature_max));
          },
          "(min, max) of the features over the edges, (4,) each.")
      .def_property_readonly(
          "score_range",
          [](const NamedRelation& r) {
            return py::make_tuple(vector_copy(r.relation.score_min),
                                  vector_copy(r.relation.score_max));
          },
          "(min, max) of the scores, (num_params,) each.")
      .def_property_readonly(
          "edges_per_shape",
          [](const NamedRelation& r) {
            return py::make_tuple(r.relation.edges_per_shape_min, r.relation.edges_per_shape_max);
          },
          "(A_min, A_max): fewest and most edges of the relation in one shape (eq. 4.12).")
      .def(
          "to_dict",
          [](const NamedRelation& r) {
            LabelSet names;
            names.names.resize(
                static_cast<size_t>(std::max(r.relation.label_a, r.relation.label_b) + 1));
            names.names.at(static_cast<size_t>(r.relation.label_a)) = r.label_a;
            names.names.at(static_cast<size_t>(r.relation.label_b)) = r.label_b;
            return to_python(relation_to_json(r.relation, &names));
          },
          "The relation as `partsynth relations --json --edges` prints it.")
      .def("__repr__", [](const NamedRelation& r) {
        return "<partsynth.Relation " + r.name() + ": " + std::to_string(r.relation.edges.size()) +
               " edges, " + parameter_mode_name(r.relation.mode) + ">";
      });
}

}  // namespace partsynth::python

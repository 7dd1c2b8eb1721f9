// The co-analysis stage (thesis §4.2): per-face features, individual segmentation, the whole
// co-analysis with the CLI's options, and its evaluation against ground truth.
#include <filesystem>
#include <map>
#include <optional>
#include <variant>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "database_handle.h"
#include "long_call.h"
#include "options.h"
#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/coanalysis/coanalyze.h"
#include "partsynth/coanalysis/evaluation/evaluate_segmentations.h"
#include "partsynth/coanalysis/evaluation/labeling_accuracy.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/coanalysis/segmentation/segmentation_store.h"
#include "partsynth/core/error.h"
#include "partsynth/io/ground_truth_labels.h"

namespace partsynth::python {
namespace {

namespace fs = std::filesystem;
using Weights = std::optional<std::map<std::string, double>>;
using Count = std::variant<int, std::string>;

py::dict features(DatabaseHandle& h, const Weights& weights, const std::string& up, int sdf_rays,
                  int samples, int sc_clusters, const py::object& progress) {
  FeatureOptions o = feature_options(weights, {}, up);
  o.sdf_rays = sdf_rays;
  o.geodesic_samples = samples;
  o.sc_clusters = sc_clusters;
  o.validate();
  auto all = std::make_shared<std::vector<FaceFeatures>>();
  std::vector<std::string> names;
  FeatureCacheReport report;
  run_long_call(progress, [&](ProgressRelay& relay) {
    std::lock_guard<std::mutex> lock(h.mutex);
    for (const auto& r : h.db.list_shapes()) names.push_back(r.name);
    Progress counter("features", static_cast<long>(names.size()), false);
    Watched w(relay, counter, "features", false);  // nested TBB loops: never stopped inside
    *all = load_or_compute_features(h.db, o, &counter, &report);
  });
  // Columns of Fortran-ordered #F×k matrices are contiguous: one view per feature, no copy.
  const py::capsule owner = keep_alive(all);
  py::dict out;
  for (size_t s = 0; s < all->size(); ++s) {
    const FaceFeatures& f = (*all)[s];
    py::dict cols;
    for (int c = 0; c < f.num_features(); ++c) {
      py::array a = py::array_t<double>({static_cast<py::ssize_t>(f.num_faces())}, {sizeof(double)},
                                        f.values.col(c).data(), owner);
      py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
      cols[py::str(f.names[static_cast<size_t>(c)])] = a;
    }
    out[py::str(names.at(s))] = cols;
  }
  return out;
}

/// "auto" or a count ≥ 1 into a SegmentationKey's n_segments (0 = auto).
int segment_count(const Count& segments) {
  if (const auto* text = std::get_if<std::string>(&segments)) {
    if (*text == "auto") return 0;
    throw UsageError("segments must be a positive integer or 'auto', got '" + *text + "'");
  }
  const int n = std::get<int>(segments);
  if (n < 1) throw UsageError("segments must be >= 1, got " + std::to_string(n));
  return n;
}

py::dict segment(DatabaseHandle& h, const std::string& method, const Count& segments,
                 const py::object& progress) {
  SegmentationKey key;
  key.method = method;
  make_segmentation_algorithm(method);  // UsageError listing the methods
  key.n_segments = segmentation_ignores_count(method) ? 0 : segment_count(segments);
  SegmentDatabaseReport report;
  run_long_call(progress, [&](ProgressRelay& relay) {
    std::lock_guard<std::mutex> lock(h.mutex);
    Progress counter("segment", static_cast<long>(h.db.list_shapes().size()), false);
    Watched w(relay, counter, "segment", false);
    report = segment_database(h.db, key, &counter);
  });
  py::dict d;
  d["method"] = key.method;
  d["segments"] =
      key.n_segments > 0 ? py::object(py::int_(key.n_segments)) : py::object(py::str("auto"));
  d["computed"] = report.computed;
  d["reused"] = report.reused;
  d["notes"] = report.notes;
  return d;
}

py::dict segmentation(DatabaseHandle& h, const std::optional<std::string>& key_text) {
  std::vector<std::vector<int>> segs;
  std::vector<std::string> names;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(h.mutex);
    std::optional<SegmentationKey> key;
    if (key_text) key = SegmentationKey::parse(*key_text);
    segs = load_segmentations(h.db, key);
    for (const auto& r : h.db.list_shapes()) names.push_back(r.name);
  }
  py::dict out;
  for (size_t i = 0; i < segs.size(); ++i)
    out[py::str(names.at(i))] = py::array_t<int>(segs[i].size(), segs[i].data());
  return out;
}

py::dict coanalyze(DatabaseHandle& h, const std::string& segment_method, int segments,
                   const std::string& cluster, const Count& clusters, bool refine,
                   std::optional<double> smoothness, std::optional<int> iterations,
                   const Weights& weights, const std::string& up, bool keep_names,
                   const py::object& progress) {
  const CoanalysisOptions o = coanalysis_options(py::dict(
      py::arg("segment") = segment_method, py::arg("segments") = segments,
      py::arg("cluster") = cluster, py::arg("clusters") = clusters, py::arg("refine") = refine,
      py::arg("smoothness") = smoothness, py::arg("iterations") = iterations,
      py::arg("weights") = weights, py::arg("up") = up, py::arg("keep_names") = keep_names));
  CoanalyzeReport r;
  run_long_call(progress, [&](ProgressRelay& relay) {
    std::lock_guard<std::mutex> lock(h.mutex);
    std::optional<Watched> watched;
    CoanalysisSteps steps;
    steps.begin = [&](const std::string& step, const Progress& counter) {
      relay.check_stop();  // between steps: nothing is written then
      watched.emplace(relay, counter, step, false);
    };
    steps.end = [&](const std::string&) { watched.reset(); };
    r = coanalyze_database(h.db, o, /*show_progress=*/false, steps);
  });
  py::dict d;
  d["shapes"] = r.shapes;
  d["num_labels"] = r.num_labels;
  d["labels"] = r.label_names;
  py::list stats;
  for (const auto& l : r.diagnostics.labels) {
    py::dict s;
    s["name"] = l.name;
    s["shapes"] = l.shapes;
    s["shape_share"] = l.shape_share;
    s["area_share"] = l.area_share;
    stats.append(s);
  }
  d["label_statistics"] = stats;
  d["single_label_shapes"] = r.diagnostics.single_label_shapes;
  d["degenerate"] = r.diagnostics.degenerate();
  d["warnings"] = r.diagnostics.warnings;
  d["features_computed"] = r.features.computed;
  d["features_cached"] = r.features.cached;
  py::dict seconds;
  seconds["features"] = r.seconds_features;
  seconds["segmentation"] = r.seconds_segmentation;
  seconds["clustering"] = r.seconds_clustering;
  seconds["refinement"] = r.seconds_refinement;
  d["seconds"] = seconds;
  return d;
}

py::dict scores_dict(const SegmentationScores& x) {
  py::dict d;
  d["rand_index"] = x.rand_index;
  d["hamming"] = x.hamming;
  d["cut_discrepancy"] = x.cut_discrepancy;
  d["gce"] = x.gce;
  d["lce"] = x.lce;
  return d;
}

py::dict evaluate(DatabaseHandle& h, const fs::path& gt,
                  const std::optional<fs::path>& label_names) {
  if (!fs::is_directory(gt)) throw InputError(gt.string(), "", "not a folder");
  py::dict d;
  d["ground_truth"] = gt.string();
  if (!is_label_ground_truth_folder(gt)) {  // Princeton benchmark layout
    SegmentationEvaluation ev;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(h.mutex);
      ev = evaluate_stored_segmentations(h.db, gt);
    }
    d["measure"] = "segmentation";
    d["overall"] = scores_dict(ev.overall);
    py::dict cats, shapes;
    for (const auto& c : ev.categories) cats[py::str(c.category)] = scores_dict(c.mean);
    for (const auto& s : ev.shapes) shapes[py::str(s.shape)] = scores_dict(s.scores);
    d["categories"] = cats;
    d["shapes"] = shapes;
    d["notes"] = ev.notes;
    return d;
  }
  Collection c;
  LabelingAccuracy acc;
  GroundTruthLabels truth;
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(h.mutex);
    c = h.db.load_collection();
    if (c.shapes.empty()) throw UsageError(h.db.path().string() + ": the collection has no shapes");
    truth = read_ground_truth_labels(c.shapes, gt, label_names.value_or(fs::path()));
    std::vector<std::vector<int>> predicted;
    for (const Shape& s : c.shapes)
      predicted.emplace_back(s.labels.data(), s.labels.data() + s.labels.size());
    acc = labeling_accuracy(collection_face_areas(c.shapes), predicted, truth.labels);
  }
  d["measure"] = "labeling accuracy";
  d["overall"] = acc.overall;
  py::dict matching, shapes;
  for (size_t p = 0; p < acc.matching.size(); ++p) {
    const std::string name = p < c.labels.names.size() ? c.labels.names[p] : std::to_string(p);
    matching[py::str(name)] =
        acc.matching[p] >= 0
            ? py::object(py::str(truth.names[static_cast<size_t>(acc.matching[p])]))
            : py::object(py::none());
  }
  for (size_t i = 0; i < c.shapes.size(); ++i) shapes[py::str(c.shapes[i].name)] = acc.per_shape[i];
  d["matching"] = matching;
  d["shapes"] = shapes;
  return d;
}

}  // namespace

void bind_coanalysis(py::module_& m) {
  auto db = py::reinterpret_borrow<py::class_<DatabaseHandle, DatabasePtr>>(m.attr("Database"));
  m.attr("feature_names") = feature_names();
  m.attr("segmentation_methods") = segmentation_algorithm_names();
  m.attr("clustering_methods") = clustering_algorithm_names();
  db.def("features", &features, py::arg("weights") = py::none(), py::arg("up") = "y",
         py::arg("sdf_rays") = FeatureOptions().sdf_rays,
         py::arg("samples") = FeatureOptions().geodesic_samples,
         py::arg("sc_clusters") = FeatureOptions().sc_clusters, py::arg("progress") = py::none(),
         R"doc(Per-face co-analysis features (thesis §4.2.1), computed or read from the database's
cache, as `partsynth features`: {shape name: {feature name: #F float64 array}} (read-only views,
no copy). weights: {name: w} over feature_names (missing = 1, 0 = skip the feature); "sc" holds
the Shape Context cluster index. progress(stage, done, total) per shape.)doc");
  db.def("segment", &segment, py::arg("method") = CoanalysisOptions().segmentation,
         py::arg("segments") = "auto", py::arg("progress") = py::none(),
         R"doc(Individual segmentation (thesis §4.2.2) of every shape, stored in the database, as
`partsynth segment`: method one of segmentation_methods, segments a count or 'auto'. Returns
{method, segments, computed, reused, notes}.)doc");
  db.def("segmentation", &segmentation, py::arg("key") = py::none(),
         "The stored segmentation (default: the current one; key 'METHOD:N' or 'METHOD:auto') "
         "as {shape name: #F int32 segment ids}. Raises UsageError when there is none.");
  db.def("coanalyze", &coanalyze, py::arg("segment") = CoanalysisOptions().segmentation,
         py::arg("segments") = CoanalysisOptions().segments,
         py::arg("cluster") = CoanalysisOptions().clustering,
         py::arg("clusters") = Count(CoanalysisOptions().clusters),
         py::arg("refine") = CoanalysisOptions().refine, py::arg("smoothness") = py::none(),
         py::arg("iterations") = py::none(), py::arg("weights") = py::none(), py::arg("up") = "y",
         py::arg("keep_names") = false, py::arg("progress") = py::none(),
         R"doc(The co-analysis (thesis §4.2) with the options of `partsynth coanalyze`: features,
segmentation (segment, segments), clustering (cluster, clusters = a count or 'auto' for the
eigengap estimate), optional refinement (refine, smoothness, iterations), feature weights laid
over the defaults (gc=0, cf=0, others 1), up axis, keep_names. Writes the labels of every shape
in one transaction (run analyze() again afterwards). progress(step, done, total) for the steps
"features", "segment", "cluster", "refine", "write"; a callback that raises (or Ctrl-C) stops the
stage at the next step, leaving the labels unchanged. Returns the report of `coanalyze --json`.)doc");
  db.def("evaluate", &evaluate, py::arg("gt"), py::arg("label_names") = py::none(),
         R"doc(Evaluate against ground truth, as `partsynth eval`: a folder of <shape>.seg files
(COSEG layout) gives the labeling accuracy of the stored labels {measure, overall, matching,
shapes} (label_names: the CSV naming the ground-truth labels); a Princeton benchmark folder
(<id>/<id>_<k>.seg) scores the stored segmentation {measure, overall, categories, shapes, notes}.)doc");
}

}  // namespace partsynth::python

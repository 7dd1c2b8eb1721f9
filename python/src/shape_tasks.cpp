// The per-shape stages of coanalyze and analyze as functions of arrays — features (thesis
// §4.2.1), individual segmentation (§4.2.2), shape graph and spatial features (§4.3.1–4.3.2) —
// to run where the database is not (Dask workers, docs/SCALE.md), and the database side: which
// shapes have no valid stored result for given options, and storing results computed elsewhere
// into the same per-shape caches coanalyze / analyze read (one transaction per call).
#include <memory>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <tbb/task_arena.h>

#include "arrays.h"
#include "database_handle.h"
#include "options.h"
#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/coanalysis/features/feature_cache_entry.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/coanalysis/segmentation/segmentation_store.h"
#include "partsynth/core/error.h"
#include "partsynth/param/shape_analysis.h"

namespace partsynth::python {
namespace {

/// Run `work` with the GIL released on at most `threads` TBB threads (0: TBB's default). A Dask
/// worker runs one task per thread, so one thread per task keeps a worker within its cores.
template <class Work>
void run_on_threads(int threads, const Work& work) {
  if (threads < 0) throw UsageError("threads must be >= 0, got " + std::to_string(threads));
  py::gil_scoped_release release;
  tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
  arena.execute(work);
}

/// The segmentation coanalyze uses with `o`.
SegmentationKey segmentation_key(const CoanalysisOptions& o) {
  if (o.segments < 1 && !segmentation_ignores_count(o.segmentation))
    throw UsageError("--segments must be >= 1");
  return SegmentationKey{o.segmentation, o.segments};
}

/// True when coanalyze with `o` reads features (its clustering needs them, or it refines).
bool needs_features(const CoanalysisOptions& o) {
  return make_clustering_algorithm(o.clustering)->requires_features() || o.refines();
}

py::dict shape_features(const std::string& name, py::handle V, py::handle F,
                        const py::dict& options, int threads) {
  const CoanalysisOptions o = coanalysis_options(options);
  const FeatureOptions computed = feature_options_to_compute(o.features);
  computed.validate();
  const Shape shape = shape_from_arrays(name, V, F, py::none(), py::none());
  auto f = std::make_shared<FaceFeatures>();
  PreparationReport preparation;
  run_on_threads(threads, [&] {
    try {
      *f = compute_shape_features(shape.mesh, computed, &preparation);
    } catch (const UsageError& e) {
      throw InputError(name, "mesh", e.what());  // as load_or_compute_features reports it
    }
  });
  const py::capsule owner = keep_alive(f);
  py::dict d;
  d["names"] = f->names;
  d["categories"] = f->categories;
  d["values"] = matrix_view(f->values, owner);
  d["sc_histograms"] = matrix_view(f->sc_histograms, owner);
  d["preparation"] = py::bytes(encode_preparation_report(preparation));
  return d;
}

py::dict shape_segmentation(const std::string& name, py::handle V, py::handle F, py::handle labels,
                            py::handle components, const py::dict& options, int threads) {
  const CoanalysisOptions o = coanalysis_options(options);
  const SegmentationKey key = segmentation_key(o);
  const auto algorithm = make_segmentation_algorithm(key.method);
  const Shape shape = shape_from_arrays(name, V, F, labels, components);
  std::vector<int> segments;
  std::string note;
  run_on_threads(threads, [&] {
    try {
      segments = segment_shape_for_key(shape, key, *algorithm, &note);
    } catch (const UsageError&) {
      throw;
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(name, "segmentation", e.what());  // as coanalyze reports it
    }
  });
  py::dict d;
  d["segments"] = py::array_t<int>(static_cast<py::ssize_t>(segments.size()), segments.data());
  d["note"] = note;
  return d;
}

py::bytes shape_analysis(const std::string& name, py::handle V, py::handle F, py::handle labels,
                         py::handle components, const py::dict& options, int threads) {
  const AnalysisOptions o = analysis_options(options);
  const Shape shape = shape_from_arrays(name, V, F, labels, components);
  std::string blob;
  run_on_threads(threads, [&] { blob = encode_shape_analysis(name, analyze_shape(shape, o)); });
  return py::bytes(blob);
}

const char* const k_stages = "'features', 'segmentation' or 'analysis'";

std::vector<std::string> shapes_to_compute(DatabaseHandle& h, const std::string& stage,
                                           const py::dict& options) {
  std::vector<std::string> out;
  if (stage == "analysis") {
    const AnalysisOptions o = analysis_options(options);
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(h.mutex);
    for (const auto& row : h.db.list_shapes())
      if (!has_shape_analysis(h.db, row, o)) out.push_back(row.name);
    return out;
  }
  if (stage != "features" && stage != "segmentation")
    throw UsageError("unknown stage '" + stage + "' (expected " + k_stages + ")");
  const CoanalysisOptions o = coanalysis_options(options);
  if (stage == "features") {
    o.features.validate();
    if (!needs_features(o)) return out;
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(h.mutex);
    for (const auto& row : h.db.list_shapes())
      if (!read_cached_features(h.db, row.name, h.db.geometry_hash(row.name), row.num_faces,
                                o.features))
        out.push_back(row.name);
    return out;
  }
  const SegmentationKey key = segmentation_key(o);
  make_segmentation_algorithm(key.method);
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(h.mutex);
  for (const auto& row : h.db.list_shapes())
    if (!has_segmentation(h.db, row, key)) out.push_back(row.name);
  return out;
}

/// A features dict of shape_features back into FaceFeatures and the preparation report.
FaceFeatures features_from_dict(const std::string& name, const py::dict& d,
                                PreparationReport& prep) {
  FaceFeatures f;
  try {
    f.names = d["names"].cast<std::vector<std::string>>();
    f.categories = d["categories"].cast<std::vector<int>>();
    const auto p = decode_preparation_report(d["preparation"].cast<std::string>());
    if (!p) throw InputError(name, "features", "the preparation report cannot be read");
    prep = *p;
  } catch (const py::error_already_set&) {
    throw InputError(name, "features", "expected the dict of shape_features");
  } catch (const py::cast_error&) {
    throw InputError(name, "features", "expected the dict of shape_features");
  }
  f.values = double_matrix(d["values"], name + ": features values");
  f.sc_histograms = float_matrix(d["sc_histograms"], name + ": features sc_histograms");
  return f;
}

int store_shape_results(DatabaseHandle& h, const std::string& stage, const py::dict& results,
                        const py::dict& options) {
  if (stage != "features" && stage != "segmentation" && stage != "analysis")
    throw UsageError("unknown stage '" + stage + "' (expected " + k_stages + ")");
  // Everything converted while the GIL is held, then written in one transaction without it.
  struct Item {
    std::string name;
    FaceFeatures features;
    PreparationReport preparation;
    std::vector<int> segments;
    std::string blob;
  };
  std::vector<Item> items;
  for (const auto& [k, v] : results) {
    Item it;
    it.name = py::str(k);
    if (stage == "features") {
      if (!py::isinstance<py::dict>(v)) throw InputError(it.name, "features", "expected a dict");
      it.features =
          features_from_dict(it.name, py::reinterpret_borrow<py::dict>(v), it.preparation);
    } else if (stage == "segmentation") {
      py::handle seg = py::isinstance<py::dict>(v)
                           ? py::handle(py::reinterpret_borrow<py::dict>(v)["segments"])
                           : v;
      const py::array a = py::array::ensure(seg);
      if (!a || a.ndim() != 1)
        throw InputError(it.name, "segmentation", "expected a 1-D array of segment ids");
      const Eigen::VectorXi ids = face_vector(a, a.shape(0), it.name + ": segments");
      it.segments.assign(ids.data(), ids.data() + ids.size());
    } else {
      if (!py::isinstance<py::bytes>(v))
        throw InputError(it.name, "analysis result", "expected bytes");
      it.blob = v.cast<std::string>();
    }
    items.push_back(std::move(it));
  }
  CoanalysisOptions co;
  AnalysisOptions ao;
  if (stage == "analysis")
    ao = analysis_options(options);
  else
    co = coanalysis_options(options);
  const std::optional<SegmentationKey> key =
      stage == "segmentation" ? std::optional(segmentation_key(co)) : std::nullopt;
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(h.mutex);
  h.db.transaction([&] {
    for (const Item& it : items) {
      const auto row = h.db.find_shape(it.name);
      if (!row) throw UsageError("no shape named " + it.name + " in " + h.db.path().string());
      if (stage == "features")
        store_computed_features(h.db, row->name, h.db.geometry_hash(row->name), row->num_faces,
                                co.features, it.features, it.preparation);
      else if (stage == "segmentation")
        store_segmentation(h.db, *row, *key, it.segments);
      else
        store_shape_analysis(h.db, *row, ao, it.blob);
    }
  });
  return static_cast<int>(items.size());
}

}  // namespace

void bind_shape_tasks(py::module_& m) {
  auto db = py::reinterpret_borrow<py::class_<DatabaseHandle, DatabasePtr>>(m.attr("Database"));
  m.def("shape_features", &shape_features, py::arg("name"), py::arg("V"), py::arg("F"),
        py::arg("options") = py::dict(), py::arg("threads") = 1,
        R"doc(One shape's co-analysis features (thesis §4.2.1) from arrays, as coanalyze computes
them for `options` (the keywords of Database.coanalyze as a dict): {names, categories, values
(#F×k float64), sc_histograms (#F×bins float32, raw: the Shape Context is quantized over the
collection later), preparation (bytes)}, for Database.store_shape_results("features", ...).
threads: TBB threads (0 = all). Raises InputError naming the shape for a bad mesh.)doc");
  m.def("shape_segmentation", &shape_segmentation, py::arg("name"), py::arg("V"), py::arg("F"),
        py::arg("labels") = py::none(), py::arg("components") = py::none(),
        py::arg("options") = py::dict(), py::arg("threads") = 1,
        R"doc(One shape's individual segmentation (thesis §4.2.2) from arrays, as coanalyze makes
it for `options` (segment, segments): {segments: #F int32 ids, note: '' or why the count was
reduced}, for Database.store_shape_results("segmentation", ...).)doc");
  m.def("shape_analysis", &shape_analysis, py::arg("name"), py::arg("V"), py::arg("F"),
        py::arg("labels") = py::none(), py::arg("components") = py::none(),
        py::arg("options") = py::dict(), py::arg("threads") = 1,
        R"doc(One shape's graph and spatial features (thesis §4.3.1–4.3.2) from arrays, as analyze
computes them for `options` (the keywords of Database.analyze as a dict), in their stored form
(bytes, JSON), for Database.store_shape_results("analysis", ...). Raises InputError naming the
shape when a value comes out NaN or infinite.)doc");
  db.def("shapes_to_compute", &shapes_to_compute, py::arg("stage"), py::arg("options") = py::dict(),
         R"doc(The names (import order) of the shapes without a valid stored result of `stage`
for `options`: 'features' (coanalyze's options; none when its clustering needs no features and it
does not refine), 'segmentation' (coanalyze's options) or 'analysis' (analyze's options).)doc");
  db.def("store_shape_results", &store_shape_results, py::arg("stage"), py::arg("results"),
         py::arg("options") = py::dict(),
         R"doc(Store per-shape results computed elsewhere ({shape name: result of shape_features,
shape_segmentation or shape_analysis} for stage 'features', 'segmentation' or 'analysis', with
the options they were computed with) in ONE transaction, into the caches coanalyze and analyze
read. Returns how many were stored. Raises InputError naming the shape for a result that does
not fit it (nothing of the call is stored then).)doc");
}

}  // namespace partsynth::python

// Tested by tests/coanalysis/clustering/coanalyze_cli_test.cpp (the whole co-analysis;
// coseg_chairs_test.cpp runs it on real chairs).
#include "partsynth/coanalysis/coanalyze.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <exception>
#include <memory>
#include <mutex>

#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"
#include "partsynth/coanalysis/evaluation/hungarian.h"
#include "partsynth/coanalysis/preparation/set_aside_labels.h"
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/coanalysis/segmentation/segmentation_store.h"
#include "partsynth/core/error.h"
#include "partsynth/store/database.h"

namespace partsynth {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Renumber labels densely in order of first appearance; returns the count.
int densify(std::vector<std::vector<int>>& labels) {
  std::map<int, int> m;
  for (auto& shape : labels)
    for (int& l : shape) l = m.emplace(l, static_cast<int>(m.size())).first->second;
  return static_cast<int>(m.size());
}

/// "label0".."label{k-1}", or with keep_names the stored name overlapping each label most.
std::vector<std::string> label_names(const Collection& c,
                                     const std::vector<std::vector<int>>& labels, int k,
                                     bool keep_names) {
  std::vector<std::string> names;
  for (int i = 0; i < k; ++i) names.push_back("label" + std::to_string(i));
  if (!keep_names || c.labels.size() == 0) return names;
  Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(k, c.labels.size());
  const auto areas = collection_face_areas(c.shapes);
  for (size_t s = 0; s < c.shapes.size(); ++s)
    for (int f = 0; f < c.shapes[s].num_faces(); ++f) {
      const int old = c.shapes[s].labels[f];
      if (old >= 0 && old < c.labels.size())
        overlap(labels[s][static_cast<size_t>(f)], old) += areas[s][f];
    }
  const std::vector<int> match = min_cost_assignment(-overlap);
  for (int i = 0; i < k; ++i) {
    const int m = match[static_cast<size_t>(i)];
    if (m >= 0 && overlap(i, m) > 0)
      names[static_cast<size_t>(i)] = c.labels.names[static_cast<size_t>(m)];
  }
  // A kept name may collide with a generated "labelN": make every name unique.
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < i; ++j)
      if (names[static_cast<size_t>(i)] == names[static_cast<size_t>(j)])
        names[static_cast<size_t>(i)].append("_").append(std::to_string(i));
  return names;
}

}  // namespace

std::vector<double> clustering_weights(const FaceFeatures& layout, const FeatureOptions& options) {
  std::vector<double> w;
  for (const std::string& n : layout.names) w.push_back(options.weight(n));
  return w;
}

RefinementOptions refinement_options(const FaceFeatures& layout, const CoanalysisOptions& options) {
  RefinementOptions ro = options.refinement;
  if (ro.model.feature_weights.empty())
    for (const std::string& n : layout.names) {
      const auto it = options.refinement_weights.find(n);
      ro.model.feature_weights.push_back(it == options.refinement_weights.end() ? 1.0 : it->second);
    }
  return ro;
}

std::vector<std::vector<int>> segment_shapes(const std::vector<Shape>& shapes,
                                             const CoanalysisOptions& options, Progress* progress) {
  const auto algo = make_segmentation_algorithm(options.segmentation);
  if (options.segments < 1 && !segmentation_ignores_count(options.segmentation))
    throw UsageError("--segments must be >= 1");
  std::vector<std::vector<int>> out(shapes.size());
  std::mutex m;
  std::exception_ptr first;
  tbb::parallel_for(size_t(0), shapes.size(), [&](size_t s) {
    try {
      out[s] = algo->segment(shapes[s], options.segments);
      if (out[s].size() != static_cast<size_t>(shapes[s].num_faces()))
        throw Error("segmentation returned " + std::to_string(out[s].size()) + " ids for " +
                    std::to_string(shapes[s].num_faces()) + " faces");
    } catch (const UsageError&) {
      const std::lock_guard lock(m);
      if (!first) first = std::current_exception();
    } catch (const PreconditionError&) {
      const std::lock_guard lock(m);
      if (!first) first = std::current_exception();
    } catch (const std::exception& e) {
      const std::lock_guard lock(m);
      if (!first)
        first = std::make_exception_ptr(InputError(shapes[s].name, "segmentation", e.what()));
    }
    if (progress) progress->tick();
  });
  if (first) std::rethrow_exception(first);
  return out;
}

CoanalysisResult cluster_and_refine(const std::vector<Shape>& shapes,
                                    std::vector<FaceFeatures> features,
                                    std::vector<std::vector<int>> segments,
                                    const CoanalysisOptions& options, Progress* progress) {
  if (shapes.empty()) throw UsageError("co-analysis: the collection has no shapes");
  const auto clustering = make_clustering_algorithm(options.clustering);
  if (!options.auto_clusters && options.clusters < 1 && options.clustering != "passthrough")
    throw UsageError("--clusters must be >= 1");
  CoanalysisResult r;
  r.features = std::move(features);
  r.segments = std::move(segments);
  ClusteringInput in;
  in.shapes = &shapes;
  in.features = &r.features;
  in.segments = &r.segments;
  in.n_clusters = options.clusters;
  in.auto_clusters = options.auto_clusters;
  if (!r.features.empty())
    in.feature_weights = clustering_weights(r.features.front(), options.features);
  r.clusters = clustering->cluster(in);
  r.num_labels = densify(r.clusters);
  r.labels = r.clusters;
  if (options.refines()) {
    if (r.features.empty()) throw PreconditionError("refinement: features are required");
    r.labels = refine_labels(shapes, r.features, r.clusters, r.num_labels,
                             refinement_options(r.features.front(), options), progress);
    r.num_labels = densify(r.labels);
  }
  return r;
}

CoanalysisResult coanalyze_shapes(const std::vector<Shape>& shapes,
                                  std::vector<FaceFeatures> features,
                                  const CoanalysisOptions& options, Progress* progress) {
  auto segments = segment_shapes(shapes, options, progress);
  return cluster_and_refine(shapes, std::move(features), std::move(segments), options, nullptr);
}

CoanalyzeReport coanalyze_database(Database& db, const CoanalysisOptions& options,
                                   bool show_progress, const CoanalysisSteps& steps) {
  const Collection c = db.load_collection();
  if (c.shapes.empty()) throw UsageError(db.path().string() + ": the collection has no shapes");
  const auto clustering = make_clustering_algorithm(options.clustering);
  make_segmentation_algorithm(options.segmentation);  // fail on a bad name before the features
  CoanalyzeReport report;
  report.shapes = static_cast<int>(c.shapes.size());
  const long n = static_cast<long>(c.shapes.size());
  // One step: a counter (drawn as a bar when show_progress), the observer around the work.
  const auto step = [&](const std::string& name, long total, const auto& work) {
    Progress counter(name, total, show_progress && total > 0);
    if (steps.begin) steps.begin(name, counter);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      work(counter);
    } catch (...) {
      if (steps.end) steps.end(name);  // while the counter still exists
      throw;
    }
    counter.done();
    if (steps.end) steps.end(name);
    return seconds_since(t0);
  };
  std::vector<FaceFeatures> features;
  if (clustering->requires_features() || options.refines())
    report.seconds_features = step("features", n, [&](Progress& p) {
      features = load_or_compute_features(db, options.features, &p, &report.features);
    });
  std::vector<std::vector<int>> segments;
  report.seconds_segmentation = step("segment", n, [&](Progress& p) {
    // Stored per shape (segmentation_store.h), reused when still valid.
    const SegmentationKey key{options.segmentation, options.segments};
    segment_database(db, key, &p);
    segments = load_segmentations(db, key);
  });
  CoanalysisResult r;
  report.seconds_clustering = step("cluster", 0, [&](Progress&) {
    CoanalysisOptions cluster_only = options;
    cluster_only.refine = false;
    r = cluster_and_refine(c.shapes, std::move(features), std::move(segments), cluster_only);
  });
  if (options.refines())
    report.seconds_refinement = step("refine", n * options.refinement.iterations, [&](Progress& p) {
      r.labels = refine_labels(c.shapes, r.features, r.clusters, r.num_labels,
                               refinement_options(r.features.front(), options), &p);
      r.num_labels = densify(r.labels);
    });
  // Faces the preparation set aside take the label of the face they got their features from.
  for (size_t s = 0; s < c.shapes.size() && s < report.features.preparation.size(); ++s) {
    const PreparationReport& pr = report.features.preparation[s];
    if (pr.degenerate_faces + pr.duplicate_faces == 0) continue;
    copy_labels_to_set_aside_faces(prepare_shape(c.shapes[s].mesh, options.features.preparation),
                                   r.labels[s]);
  }
  report.num_labels = r.num_labels;
  report.label_names = label_names(c, r.labels, r.num_labels, options.keep_names);
  report.diagnostics = diagnose_labels(c.shapes, r.labels, report.label_names);
  step("write", 0, [&](Progress&) {
    LabelSet labels;
    for (const auto& name : report.label_names) labels.add(name);
    db.transaction([&] {
      db.put_labels(labels);
      for (size_t s = 0; s < c.shapes.size(); ++s) {
        Shape shape = c.shapes[s];
        shape.labels = Eigen::Map<const Eigen::VectorXi>(r.labels[s].data(), shape.num_faces());
        db.put_shape(shape);
      }
    });
  });
  return report;
}

}  // namespace partsynth

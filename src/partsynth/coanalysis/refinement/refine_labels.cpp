#include "partsynth/coanalysis/refinement/refine_labels.h"

#include <tbb/parallel_for.h>

#include <string>
#include <utility>

#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/clustering/supported_clusters.h"
#include "partsynth/coanalysis/evaluation/label_diagnostics.h"
#include "partsynth/core/error.h"
#include "partsynth/geometry/dual_graph.h"

namespace partsynth {
namespace {

/// Per label, whether any face of the collection carries it.
std::vector<char> labels_present(const std::vector<std::vector<int>>& labels, int num_labels) {
  std::vector<char> present(static_cast<size_t>(num_labels), 0);
  for (const auto& shape : labels)
    for (int l : shape) present[static_cast<size_t>(l)] = 1;
  return present;
}

}  // namespace

std::vector<std::vector<int>> refine_labels(const std::vector<Shape>& shapes,
                                            const std::vector<FaceFeatures>& features,
                                            const std::vector<std::vector<int>>& initial,
                                            int num_labels, const RefinementOptions& options,
                                            Progress* progress) {
  if (features.size() != shapes.size() || initial.size() != shapes.size())
    throw PreconditionError("refinement: " + std::to_string(shapes.size()) + " shapes, " +
                            std::to_string(features.size()) + " feature sets, " +
                            std::to_string(initial.size()) + " labelings");
  if (options.iterations < 0) throw UsageError("refinement: iterations must be >= 0");
  if (shapes.empty() || options.iterations == 0) return initial;
  for (size_t s = 0; s < shapes.size(); ++s)
    if (features[s].num_faces() != shapes[s].num_faces() || features[s].num_features() == 0)
      throw PreconditionError("refinement: shape " + shapes[s].name + " has no features for its " +
                              std::to_string(shapes[s].num_faces()) + " faces");
  const std::vector<Eigen::VectorXd> areas = collection_face_areas(shapes);
  // The smoothness term depends only on the geometry. It is rebuilt per shape and round rather
  // than kept for every shape (the dual edge lists were a fifth of the stage's memory).
  face_smoothness(DualGraph{}, options.smoothness);  // validates the options up front
  std::vector<std::vector<int>> labels = initial;
  std::vector<std::string> names;
  for (int l = 0; l < num_labels; ++l) names.push_back(std::to_string(l));
  LabelDiagnostics diagnostics = diagnose_labels(shapes, labels, names);
  for (int it = 0; it < options.iterations; ++it) {
    const LabelFeatureModel model =
        fit_label_model(features, areas, labels, num_labels, options.model);
    const std::vector<std::vector<int>> before = labels;
    std::vector<char> changed(shapes.size(), 0);
    tbb::parallel_for(size_t(0), shapes.size(), [&](size_t s) {
      const int nf = shapes[s].num_faces();
      if (nf == 0) return;
      PottsEnergy e;
      e.unary = label_costs(model, features[s]);
      const double mean_area = areas[s].sum() / nf;
      for (int f = 0; f < nf; ++f) e.unary.row(f) *= mean_area > 0 ? areas[s][f] / mean_area : 1.0;
      FaceSmoothness smooth =
          face_smoothness(dual_graph(shapes[s].mesh.V, shapes[s].mesh.F), options.smoothness);
      e.edges = std::move(smooth.edges);
      e.weights = std::move(smooth.weights);
      Eigen::VectorXi init = Eigen::Map<const Eigen::VectorXi>(labels[s].data(), nf);
      const Eigen::VectorXi out = alpha_expansion(e, init, options.expansion);
      for (int f = 0; f < nf; ++f)
        if (out[f] != labels[s][static_cast<size_t>(f)]) {
          labels[s][static_cast<size_t>(f)] = out[f];
          changed[s] = 1;
        }
      if (progress) progress->tick();
    });
    bool any = false;
    for (char c : changed) any = any || c;
    if (!any) break;
    // A round that takes a label off the whole collection, or makes the labeling degenerate
    // (one label over most of the area, a label left to one or two shapes, many shapes with a
    // single label), or takes a label off most of the shapes that had it (below the support the
    // clustering requires, or to fewer than half as many shapes) is undone, and the refinement
    // ends: refinement moves part boundaries, it must not remove a part from the collection.
    const std::vector<char> had = labels_present(before, num_labels);
    const std::vector<char> has = labels_present(labels, num_labels);
    bool lost = false;
    for (size_t l = 0; l < had.size(); ++l) lost = lost || (had[l] && !has[l]);
    const LabelDiagnostics now = diagnose_labels(shapes, labels, names);
    const int support =
        required_support(static_cast<int>(shapes.size()), SupportOptions{}.min_shape_share);
    for (size_t l = 0; l < now.labels.size() && l < diagnostics.labels.size(); ++l) {
      const int was = diagnostics.labels[l].shapes, is = now.labels[l].shapes;
      lost = lost || (was >= support && is < support) || 2 * is < was;
    }
    if (lost || became_degenerate(diagnostics, now, static_cast<int>(shapes.size()))) {
      labels = before;
      break;
    }
    diagnostics = now;
  }
  return labels;
}

}  // namespace partsynth

// Tested by tests/coanalysis/clustering/refine_labels_test.cpp (exact boundary weights on a tiny
// mesh).
#include "partsynth/coanalysis/refinement/face_smoothness.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "partsynth/core/error.h"

namespace partsynth {

FaceSmoothness face_smoothness(const DualGraph& graph, const SmoothnessOptions& options) {
  if (!(options.smoothness >= 0) || !std::isfinite(options.smoothness))
    throw UsageError("refinement: smoothness must be finite and >= 0");
  if (!(options.convex_factor >= 0) || !std::isfinite(options.convex_factor))
    throw PreconditionError("refinement: convex factor must be finite and >= 0");
  if (!(options.min_angle_fraction > 0 && options.min_angle_fraction <= 1))
    throw PreconditionError("refinement: minimum angle fraction must be in (0, 1]");
  FaceSmoothness s;
  double mean_len = 0;
  for (const DualEdge& e : graph.edges) mean_len += e.length;
  if (!graph.edges.empty()) mean_len /= static_cast<double>(graph.edges.size());
  if (!(mean_len > 0)) mean_len = 1;
  for (const DualEdge& e : graph.edges) {
    const double theta = e.concave ? e.angle : options.convex_factor * e.angle;
    const double frac = std::clamp(theta / std::numbers::pi, options.min_angle_fraction, 1.0);
    const double w = options.smoothness * (e.length / mean_len) * -std::log(frac);
    if (!s.edges.empty() && s.edges.back()[0] == e.f0 && s.edges.back()[1] == e.f1) {
      s.weights.back() += w;  // edges are sorted by (f0, f1): duplicates are consecutive
      continue;
    }
    s.edges.push_back({e.f0, e.f1});
    s.weights.push_back(w);
  }
  return s;
}

}  // namespace partsynth

#pragma once
/// The smoothness (pairwise) term of the label refinement: the cost of giving two adjacent faces
/// different labels, from the dihedral angle and length of their shared edge (Sidi et al. 2011,
/// Kalogerakis et al. 2010, after Shapira et al. 2008): short cuts along concave creases are
/// cheap, cuts across flat surface are expensive.
#include <array>
#include <vector>

#include "partsynth/geometry/dual_graph.h"

namespace partsynth {

struct SmoothnessOptions {
  /// λ, the overall weight against the data term. 10 is tuned on the COSEG chairs together
  /// with the label model's pseudo-count 0.05 (accuracy with refinement with an earlier SDF:
  /// 0.95–0.96 for λ = 7–10, 0.94–0.95 at 14; λ = 80 over-smooths whole parts away;
  /// docs/BENCHMARKS.md "Co-analysis").
  double smoothness = 10.0;
  double convex_factor = 0.2;         ///< convex creases count as this fraction of their angle (η)
  double min_angle_fraction = 0.005;  ///< θ/π is clamped below at this (flat edges stay finite)
};

/// Per dual edge (f0, f1): w = λ · (ℓ / ℓ̄) · (−log max(θ'/π, ε)), θ' = θ on concave edges and
/// η·θ on convex ones, ℓ̄ the mean edge length of the shape (so the term counts mesh edges, not
/// absolute lengths, and does not depend on the shape's scale). Duplicate face pairs (faces
/// sharing two edges) are merged by summing.
struct FaceSmoothness {
  std::vector<std::array<int, 2>> edges;
  std::vector<double> weights;  ///< >= 0, finite
};

/// @throws UsageError for a negative or non-finite smoothness (a user option), PreconditionError
///         for the other options out of range.
FaceSmoothness face_smoothness(const DualGraph& graph, const SmoothnessOptions& options = {});

}  // namespace partsynth

#pragma once
/// Gaussian affinity of segment distances (thesis §4.2.3, eq. 4.3).
#include <Eigen/Core>

namespace partsynth {

/// A_ij = exp(−d_ij / (2σ²)) with σ² the variance of the off-diagonal distances (eq. 4.3).
/// The thesis writes d, not d², in the exponent; this follows it (a Laplacian-like rather than
/// Gaussian kernel of the distance — it decays more slowly for large d, which keeps the graph
/// connected when a few segments are far from everything). When the variance is 0 (all
/// distances equal, or fewer than 2 segments) every affinity is 1. The diagonal is set to 0, as
/// in Ng–Jordan–Weiss spectral clustering (thesis §2.4: self-similarity carries no information
/// and would only add a constant to every degree).
/// @param D  n × n symmetric distances (>= 0, finite)
/// @return n × n symmetric affinities in (0, 1], zero diagonal
Eigen::MatrixXd gaussian_affinity(const Eigen::MatrixXd& D);

/// Self-tuning affinity with local scaling (Zelnik-Manor & Perona 2004):
///   A_ij = exp(−d_ij² / (σ_i σ_j)),  σ_i = distance from i to its `neighbors`-th nearest other node.
/// One global σ (eq. 4.3) is dominated by the spread of the whole collection: segments of a
/// dense cluster (seats, which all look alike) are then nearly equally similar to everything
/// near them, while a sparse cluster's segments (backs, legs of varied chairs) are barely linked
/// to each other. σ_i adapts the kernel to the density around each segment, so both kinds of
/// cluster stay internally connected. On the 23 COSEG chairs (8 segments each, 184 nodes) this
/// lifts the clustering accuracy from 0.836 (eq. 4.3) to 0.886; k = 6–10 give 0.872–0.886,
/// k = 3 breaks the graph apart (docs/BENCHMARKS.md "Co-analysis"). σ_i is floored at 1e-12
/// (coincident segments); with `neighbors` >= n every σ_i is the node's largest distance.
/// @param D          n × n symmetric distances (>= 0, finite)
/// @param neighbors  k >= 1
/// @return n × n symmetric affinities in [0, 1], zero diagonal (all 1 off the diagonal when every
///         distance is 0; a 1 × 1 matrix is {0})
/// @throws UsageError when neighbors < 1 or D is not square
Eigen::MatrixXd local_scaling_affinity(const Eigen::MatrixXd& D, int neighbors);

}  // namespace partsynth

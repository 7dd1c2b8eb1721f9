#pragma once
/// Histogram distances of segment clustering (thesis §4.2.3, eq. 4.1 and 4.2).
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/clustering/segment_histograms.h"

namespace partsynth {

/// Bhattacharyya distance of two normalized histograms (eq. 4.1):
/// d_B = −ln Σ_k sqrt(h_i(k) h_j(k)). The coefficient is clamped to [1e-12, 1] before the log
/// (guard against ln 0 for disjoint histograms: the distance is then at most −ln 1e-12 ≈ 27.6,
/// never infinite; ≥ 0 always).
double bhattacharyya_distance(const Eigen::Ref<const Eigen::RowVectorXd>& a,
                              const Eigen::Ref<const Eigen::RowVectorXd>& b);

/// Combined distance of every pair of segments (eq. 4.2, weighted):
/// d_S(i, j) = sqrt( Σ_f w_f · d_B(h_i^f, h_j^f)² ).
/// The weights enter under the square root, multiplying each feature's squared distance (a
/// weighted Euclidean norm; w_f = 1 for every feature is exactly eq. 4.2, w_f = 0 drops f).
/// @param weights  one per histogram column (>= 0, finite), or empty for all 1
/// @return n × n, symmetric, zero diagonal
/// @throws PreconditionError on a wrong weight count or a negative / non-finite weight.
Eigen::MatrixXd segment_distances(const SegmentHistograms& H, const std::vector<double>& weights);

}  // namespace partsynth

#pragma once
/// Eq. 4.1–4.2 evaluated pair by pair: the segments' square-rooted histograms, from which the
/// Bhattacharyya coefficient of any pair is one dot product per feature. Segment clustering
/// (thesis §4.2.3) needs the distance only for the pairs its neighbour search proposes
/// (neighbor_graph.h), never the whole n × n matrix.
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/clustering/segment_histograms.h"

namespace partsynth {

class HistogramMetric {
 public:
  HistogramMetric() = default;
  /// @param weights  one per histogram column (>= 0, finite), or empty for all 1
  /// @throws PreconditionError on a wrong weight count or a negative / non-finite weight.
  HistogramMetric(const SegmentHistograms& H, const std::vector<double>& weights);

  int size() const { return n_; }
  /// d_S(i, j) = sqrt( Σ_f w_f · d_B(h_i^f, h_j^f)² ) (eq. 4.1–4.2; see segment_distances).
  double operator()(int i, int j) const;
  /// Squared distance, the sum under the root.
  double squared(int i, int j) const;
  /// The Hellinger embedding of every segment: per feature √w_f · √h_f, concatenated
  /// (n × Σ bins). Its Euclidean distances order pairs like d_S for near pairs (d_B ≈ H²/2).
  Eigen::MatrixXd embedding() const;
  /// The dense distances among segments [begin, end) (a shape's own segments).
  Eigen::MatrixXd block(int begin, int end) const;

 private:
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  int n_ = 0;
  std::vector<RowMatrix> roots_;  ///< per used feature: n × bins, √h
  std::vector<double> weights_;   ///< per used feature: w_f > 0
};

}  // namespace partsynth

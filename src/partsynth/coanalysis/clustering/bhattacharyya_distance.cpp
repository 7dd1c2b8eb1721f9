// Tested by tests/coanalysis/clustering/histogram_clustering_test.cpp (exact distances of small
// histograms).
#include "partsynth/coanalysis/clustering/bhattacharyya_distance.h"

#include <algorithm>
#include <cmath>

#include "partsynth/coanalysis/clustering/histogram_metric.h"

namespace partsynth {

double bhattacharyya_distance(const Eigen::Ref<const Eigen::RowVectorXd>& a,
                              const Eigen::Ref<const Eigen::RowVectorXd>& b) {
  const double bc = (a.array() * b.array()).max(0.0).sqrt().sum();
  return -std::log(std::clamp(bc, 1e-12, 1.0));
}

Eigen::MatrixXd segment_distances(const SegmentHistograms& H, const std::vector<double>& weights) {
  const HistogramMetric metric(H, weights);
  return metric.block(0, metric.size());
}

}  // namespace partsynth

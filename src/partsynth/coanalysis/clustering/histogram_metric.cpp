// Tested by tests/coanalysis/clustering/histogram_clustering_test.cpp (segment distances and their
// weight checks).
#include "partsynth/coanalysis/clustering/histogram_metric.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {

HistogramMetric::HistogramMetric(const SegmentHistograms& H, const std::vector<double>& weights) {
  if (!weights.empty() && weights.size() != H.size())
    throw PreconditionError("segment distances: " + std::to_string(weights.size()) +
                            " feature weights for " + std::to_string(H.size()) + " features");
  for (double w : weights)
    if (!(w >= 0) || !std::isfinite(w))
      throw PreconditionError("feature weights must be finite and >= 0");
  n_ = H.empty() ? 0 : static_cast<int>(H.front().rows());
  for (size_t f = 0; f < H.size(); ++f) {
    const double w = weights.empty() ? 1.0 : weights[f];
    if (w == 0) continue;
    roots_.emplace_back(H[f].array().max(0.0).sqrt().matrix());
    weights_.push_back(w);
  }
}

double HistogramMetric::squared(int i, int j) const {
  double sum = 0;
  for (size_t f = 0; f < roots_.size(); ++f) {
    const double bc = roots_[f].row(i).dot(roots_[f].row(j));
    const double d = -std::log(std::clamp(bc, 1e-12, 1.0));
    sum += weights_[f] * d * d;
  }
  return sum;
}

double HistogramMetric::operator()(int i, int j) const {
  return i == j ? 0.0 : std::sqrt(squared(i, j));
}

Eigen::MatrixXd HistogramMetric::embedding() const {
  Eigen::Index cols = 0;
  for (const auto& r : roots_) cols += r.cols();
  Eigen::MatrixXd X(n_, cols);
  Eigen::Index at = 0;
  for (size_t f = 0; f < roots_.size(); ++f) {
    X.middleCols(at, roots_[f].cols()) = std::sqrt(weights_[f]) * roots_[f];
    at += roots_[f].cols();
  }
  return X;
}

Eigen::MatrixXd HistogramMetric::block(int begin, int end) const {
  const int m = end - begin;
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) D(i, j) = D(j, i) = (*this)(begin + i, begin + j);
  return D;
}

}  // namespace partsynth

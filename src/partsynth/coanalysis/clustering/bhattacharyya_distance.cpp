#include "partsynth/coanalysis/clustering/bhattacharyya_distance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {

double bhattacharyya_distance(const Eigen::Ref<const Eigen::RowVectorXd>& a,
                              const Eigen::Ref<const Eigen::RowVectorXd>& b) {
  const double bc = (a.array() * b.array()).max(0.0).sqrt().sum();
  return -std::log(std::clamp(bc, 1e-12, 1.0));
}

Eigen::MatrixXd segment_distances(const SegmentHistograms& H, const std::vector<double>& weights) {
  if (!weights.empty() && weights.size() != H.size())
    throw UsageError("segment distances: " + std::to_string(weights.size()) +
                     " feature weights for " + std::to_string(H.size()) + " features");
  for (double w : weights)
    if (!(w >= 0) || !std::isfinite(w)) throw UsageError("feature weights must be finite and >= 0");
  const Eigen::Index n = H.empty() ? 0 : H.front().rows();
  Eigen::MatrixXd D2 = Eigen::MatrixXd::Zero(n, n);
  for (size_t f = 0; f < H.size(); ++f) {
    const double w = weights.empty() ? 1.0 : weights[f];
    if (w == 0) continue;
    const Eigen::MatrixXd S = H[f].array().sqrt().matrix();
    const Eigen::MatrixXd BC = S * S.transpose();  // Bhattacharyya coefficients of all pairs
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = i + 1; j < n; ++j) {
        const double d = -std::log(std::clamp(BC(i, j), 1e-12, 1.0));
        D2(i, j) += w * d * d;
      }
  }
  Eigen::MatrixXd D = D2.cwiseSqrt();
  D.triangularView<Eigen::StrictlyLower>() = D.transpose();
  return D;
}

}  // namespace partsynth

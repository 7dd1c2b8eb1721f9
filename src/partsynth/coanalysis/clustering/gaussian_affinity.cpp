#include "partsynth/coanalysis/clustering/gaussian_affinity.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "partsynth/core/error.h"

namespace partsynth {

Eigen::MatrixXd gaussian_affinity(const Eigen::MatrixXd& D) {
  const Eigen::Index n = D.rows();
  double sum = 0, sum2 = 0;
  long count = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      sum += D(i, j);
      sum2 += D(i, j) * D(i, j);
      ++count;
    }
  double var = 0;
  if (count > 1) {
    const double mean = sum / static_cast<double>(count);
    var = std::max(0.0, (sum2 - static_cast<double>(count) * mean * mean) / static_cast<double>(count - 1));
  }
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      A(i, j) = (i == j) ? 0.0 : (var > 1e-300 ? std::exp(-D(i, j) / (2.0 * var)) : 1.0);
  return A;
}

Eigen::MatrixXd local_scaling_affinity(const Eigen::MatrixXd& D, int neighbors) {
  if (neighbors < 1) throw UsageError("local scaling affinity: neighbors must be >= 1");
  if (D.rows() != D.cols())
    throw UsageError("local scaling affinity: " + std::to_string(D.rows()) + " x " +
                     std::to_string(D.cols()) + " distances");
  const Eigen::Index n = D.rows();
  Eigen::VectorXd sigma = Eigen::VectorXd::Constant(n, 1e-12);
  std::vector<double> row;
  for (Eigen::Index i = 0; i < n; ++i) {
    row.clear();
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) row.push_back(D(i, j));
    if (row.empty()) continue;
    const size_t k = std::min(row.size(), static_cast<size_t>(neighbors)) - 1;
    std::nth_element(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(k), row.end());
    sigma[i] = std::max(row[k], 1e-12);
  }
  Eigen::MatrixXd A(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      A(i, j) = i == j ? 0.0 : std::exp(-D(i, j) * D(i, j) / (sigma[i] * sigma[j]));
  return A;
}

}  // namespace partsynth

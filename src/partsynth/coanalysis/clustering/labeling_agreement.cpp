// Tested by tests/coanalysis/clustering/landmark_segments_test.cpp (agreement and the medoid).
#include "partsynth/coanalysis/clustering/labeling_agreement.h"

#include <string>

#include "partsynth/coanalysis/evaluation/hungarian.h"
#include "partsynth/core/error.h"

namespace partsynth {

double labeling_agreement(const Eigen::VectorXi& a, const Eigen::VectorXi& b,
                          const Eigen::VectorXd& weights) {
  if (a.size() != b.size() || a.size() != weights.size())
    throw PreconditionError("labeling agreement: " + std::to_string(a.size()) + " and " +
                            std::to_string(b.size()) + " labels, " +
                            std::to_string(weights.size()) + " weights");
  if (a.size() > 0 && (a.minCoeff() < 0 || b.minCoeff() < 0))
    throw PreconditionError("labeling agreement: labels must be >= 0");
  if (weights.size() > 0 && !(weights.minCoeff() >= 0))
    throw PreconditionError("labeling agreement: weights must be >= 0");
  const double total = weights.sum();
  if (!(total > 0)) throw PreconditionError("labeling agreement: the weights sum to zero");
  const int ka = a.maxCoeff() + 1, kb = b.maxCoeff() + 1;
  Eigen::MatrixXd overlap = Eigen::MatrixXd::Zero(ka, kb);
  for (Eigen::Index i = 0; i < a.size(); ++i) overlap(a[i], b[i]) += weights[i];
  const std::vector<int> match = min_cost_assignment(-overlap);
  double agree = 0;
  for (int l = 0; l < ka; ++l)
    if (const int m = match[static_cast<size_t>(l)]; m >= 0) agree += overlap(l, m);
  return agree / total;
}

int most_agreeing_labeling(const std::vector<Eigen::VectorXi>& labelings,
                           const Eigen::VectorXd& weights) {
  if (labelings.empty()) throw PreconditionError("labeling agreement: no labelings");
  const size_t r = labelings.size();
  Eigen::MatrixXd agree =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(r));
  for (size_t i = 0; i < r; ++i)
    for (size_t j = i + 1; j < r; ++j)
      agree(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          agree(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) =
              labeling_agreement(labelings[i], labelings[j], weights);
  int best = 0;
  for (Eigen::Index i = 1; i < agree.rows(); ++i)
    if (agree.row(i).sum() > agree.row(best).sum()) best = static_cast<int>(i);
  return best;
}

}  // namespace partsynth

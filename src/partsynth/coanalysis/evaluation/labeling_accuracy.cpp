#include "partsynth/coanalysis/evaluation/labeling_accuracy.h"

#include <algorithm>
#include <string>

#include "partsynth/coanalysis/evaluation/hungarian.h"
#include "partsynth/core/error.h"

namespace partsynth {

LabelingAccuracy labeling_accuracy(const std::vector<Eigen::VectorXd>& areas,
                                   const std::vector<std::vector<int>>& predicted,
                                   const std::vector<std::vector<int>>& truth) {
  const size_t ns = areas.size();
  if (predicted.size() != ns || truth.size() != ns)
    throw PreconditionError("labeling accuracy: " + std::to_string(ns) + " shapes but " +
                            std::to_string(predicted.size()) + " predicted and " +
                            std::to_string(truth.size()) + " true labelings");
  int np = 0, nt = 0;
  for (size_t s = 0; s < ns; ++s) {
    if (predicted[s].size() != static_cast<size_t>(areas[s].size()) ||
        truth[s].size() != predicted[s].size())
      throw PreconditionError("labeling accuracy: shape " + std::to_string(s) + ": " +
                              std::to_string(predicted[s].size()) + " predicted and " +
                              std::to_string(truth[s].size()) + " true labels for " +
                              std::to_string(areas[s].size()) + " faces");
    for (size_t f = 0; f < predicted[s].size(); ++f) {
      if (predicted[s][f] < -1 || truth[s][f] < -1)
        throw PreconditionError("labeling accuracy: shape " + std::to_string(s) + ": face " +
                                std::to_string(f) + " has a label below -1");
      np = std::max(np, predicted[s][f] + 1);
      nt = std::max(nt, truth[s][f] + 1);
    }
  }
  // Per shape: the evaluated area (truth >= 0) and the overlap of predicted p with true t.
  std::vector<double> shape_area(ns, 0.0);
  std::vector<Eigen::MatrixXd> overlap(ns);
  Eigen::MatrixXd total = Eigen::MatrixXd::Zero(np, nt);
  for (size_t s = 0; s < ns; ++s) {
    overlap[s] = Eigen::MatrixXd::Zero(np, nt);
    for (size_t f = 0; f < truth[s].size(); ++f) {
      const double a = std::max(0.0, areas[s][static_cast<Eigen::Index>(f)]);
      if (truth[s][f] < 0) continue;
      shape_area[s] += a;
      if (predicted[s][f] >= 0) overlap[s](predicted[s][f], truth[s][f]) += a;
    }
    if (shape_area[s] > 0) total += overlap[s] / shape_area[s];
  }
  LabelingAccuracy r;
  r.matching = np > 0 && nt > 0 ? min_cost_assignment(-total)
                                : std::vector<int>(static_cast<size_t>(np), -1);
  r.per_shape.resize(ns);
  double sum = 0;
  for (size_t s = 0; s < ns; ++s) {
    double right = 0;
    for (int p = 0; p < np; ++p)
      if (r.matching[static_cast<size_t>(p)] >= 0)
        right += overlap[s](p, r.matching[static_cast<size_t>(p)]);
    r.per_shape[s] = shape_area[s] > 0 ? right / shape_area[s] : 1.0;
    sum += r.per_shape[s];
  }
  r.overall = ns > 0 ? sum / static_cast<double>(ns) : 0.0;
  return r;
}

}  // namespace partsynth

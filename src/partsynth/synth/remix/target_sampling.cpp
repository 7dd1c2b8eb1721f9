// Tested by tests/synth/remix_checks_test.cpp (targets drawn inside the relation's range).
#include "partsynth/synth/remix/target_sampling.h"

#include <algorithm>
#include <cmath>

#include "partsynth/core/error.h"

namespace partsynth {

Eigen::VectorXd draw_target(const Relation& relation, sample::Rng& rng, int bins) {
  if (relation.num_params < 1 || relation.scores.rows() < 1)
    throw PreconditionError("draw_target: the relation has no parameters or no edges");
  if (bins < 1) throw PreconditionError("draw_target: bins must be >= 1");
  const int rows = static_cast<int>(relation.scores.rows());
  const int row = std::min(rows - 1, rng.integer(0, rows - 1));
  Eigen::VectorXd y(relation.num_params);
  for (int p = 0; p < relation.num_params; ++p) {
    const double lo = relation.score_min[p], hi = relation.score_max[p];
    if (!(hi > lo)) {
      y[p] = lo;
      continue;
    }
    const double width = (hi - lo) / bins;
    const double t = (relation.scores(row, p) - lo) / width;
    const int b = std::clamp(static_cast<int>(std::floor(t)), 0, bins - 1);
    y[p] = std::clamp(lo + (b + rng.uniform()) * width, lo, hi);
  }
  return y;
}

}  // namespace partsynth

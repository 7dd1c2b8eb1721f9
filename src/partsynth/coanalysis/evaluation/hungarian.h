#pragma once
/// Minimum-cost assignment (Kuhn–Munkres, the Hungarian algorithm, O(n²m) with potentials), used
/// to match predicted to true labels once per collection (labeling_accuracy.h).
#include <vector>

#include <Eigen/Core>

namespace partsynth {

/// The assignment of rows to distinct columns of `cost` (n × m, finite) minimizing the total
/// cost. When n <= m every row gets a column; when n > m only m rows do (the others get -1).
/// @return per row its column or -1. @throws PreconditionError on non-finite costs.
std::vector<int> min_cost_assignment(const Eigen::MatrixXd& cost);

}  // namespace partsynth

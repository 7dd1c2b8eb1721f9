// Tested by tests/synth/remix_checks_test.cpp (each remix check on built shapes).
#include "partsynth/synth/remix/check_relations.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace partsynth {

double relation_mahalanobis(const Relation& r, const Eigen::Vector4d& x, double floor) {
  const Eigen::Matrix4d S = r.covariance + floor * Eigen::Matrix4d::Identity();
  const Eigen::Vector4d d = x - r.mean;
  return std::sqrt(std::max(0.0, d.dot(S.ldlt().solve(d))));
}

CheckResult check_relations(const SessionShape& shape, const CollectionContext& ctx,
                            double max_distance) {
  CheckResult c = start_check("relations", max_distance);
  for (int e = 0; e < shape.num_edges(); ++e) {
    const AdjacencyEdge& a = shape.graph.adjacency[static_cast<size_t>(e)];
    const int r = shape.edge_relation[static_cast<size_t>(e)];
    const Eigen::Vector4d& x = shape.base_features[static_cast<size_t>(e)];
    double d = std::numeric_limits<double>::infinity();
    if (r >= 0) d = relation_mahalanobis(ctx.analysis.relations[static_cast<size_t>(r)], x);
    c.value = std::max(c.value, d);
    c.detail.push_back({{"parts", {a.p, a.q}},
                        {"relation", r >= 0 ? nlohmann::json(ctx.relation_name(r)) : nullptr},
                        {"distance", std::isfinite(d) ? nlohmann::json(d) : nullptr},
                        {"features", {x[0], x[1], x[2], x[3]}}});
  }
  decide(c);
  return c;
}

}  // namespace partsynth

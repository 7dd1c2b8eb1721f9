#include "partsynth/param/relation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace partsynth {

const char* parameter_mode_name(ParameterMode mode) {
  switch (mode) {
    case ParameterMode::none:
      return "none";
    case ParameterMode::one_feature:
      return "one_feature";
    case ParameterMode::one_pc:
      return "one_pc";
    case ParameterMode::two_pcs:
      return "two_pcs";
    case ParameterMode::two_features:
      return "two_features";
  }
  return "?";
}

Eigen::VectorXd Relation::project(const Eigen::Vector4d& x) const {
  if (num_params == 0) return Eigen::VectorXd();
  return projection.transpose() * (x - mean);
}

Eigen::Vector4d Relation::feature_change(const Eigen::VectorXd& dy) const {
  if (num_params == 0) return Eigen::Vector4d::Zero();
  return coefficients * dy;
}

Eigen::VectorXd Relation::clamp_scores(const Eigen::VectorXd& y) const {
  Eigen::VectorXd out = y;
  for (int i = 0; i < std::min<int>(static_cast<int>(y.size()), num_params); ++i)
    out[i] = std::clamp(y[i], score_min[i], score_max[i]);
  return out;
}

Eigen::VectorXd Relation::score_at_fraction(const Eigen::VectorXd& f) const {
  return score_min + f.cwiseProduct(score_max - score_min);
}

Eigen::Vector4d Relation::clamp_features(const Eigen::Vector4d& x) const {
  return x.cwiseMax(feature_min).cwiseMin(feature_max);
}

Relation fit_relation(int label_a, int label_b, std::vector<RelationEdge> edges,
                      const std::vector<int>& edges_per_shape, const RelationOptions& options) {
  Relation r;
  r.label_a = label_a;
  r.label_b = label_b;
  r.edges = std::move(edges);
  r.standardized = options.standardized;
  const int n = static_cast<int>(r.edges.size());
  if (!edges_per_shape.empty()) {
    r.edges_per_shape_min = *std::min_element(edges_per_shape.begin(), edges_per_shape.end());
    r.edges_per_shape_max = *std::max_element(edges_per_shape.begin(), edges_per_shape.end());
  }
  r.scores.resize(n, 0);
  r.coefficients.resize(4, 0);
  r.projection.resize(4, 0);
  r.score_min.resize(0);
  r.score_max.resize(0);
  if (n == 0) {
    r.note = "no edges";
    return r;
  }
  Eigen::MatrixXd X(n, 4);
  for (int i = 0; i < n; ++i) X.row(i) = r.edges[i].x.transpose();
  r.mean = X.colwise().mean().transpose();
  r.feature_min = X.colwise().minCoeff().transpose();
  r.feature_max = X.colwise().maxCoeff().transpose();
  if (n < 2) {
    r.note = "only 1 edge: no variance, no PCA";
    return r;
  }
  const Eigen::MatrixXd Xc = X.rowwise() - r.mean.transpose();
  r.covariance = (Xc.transpose() * Xc) / double(n - 1);
  r.variance = r.covariance.diagonal();

  std::vector<int> idx;
  for (int j = 0; j < 4; ++j) {
    r.kept[j] = std::isfinite(r.variance[j]) && r.variance[j] >= options.min_variance;
    if (r.kept[j]) idx.push_back(j);
  }
  const int m = static_cast<int>(idx.size());
  if (m == 0) {
    r.note = "no feature has variance >= " + std::to_string(options.min_variance);
    return r;
  }
  Eigen::VectorXd sigma(m);
  Eigen::MatrixXd S(m, m);
  for (int a = 0; a < m; ++a) {
    sigma[a] = options.standardized ? std::sqrt(r.variance[idx[a]]) : 1.0;
    for (int b = 0; b < m; ++b) S(a, b) = r.covariance(idx[a], idx[b]);
  }
  // Correlation matrix when standardized (THESIS-NOTES 1), raw covariance otherwise.
  const Eigen::MatrixXd R =
      sigma.cwiseInverse().asDiagonal() * S * sigma.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R);
  Eigen::MatrixXd W = eig.eigenvectors().rowwise().reverse();  // descending eigenvalues
  Eigen::VectorXd lambda = eig.eigenvalues().reverse();
  for (int c = 0; c < m; ++c) {
    Eigen::Index big;
    W.col(c).cwiseAbs().maxCoeff(&big);
    if (W(big, c) < 0) W.col(c) = -W.col(c);  // deterministic sign: largest loading positive
    lambda[c] = std::max(lambda[c], 0.0);
  }
  r.pc_variances.assign(lambda.data(), lambda.data() + m);
  r.pc_directions = Eigen::MatrixXd::Zero(4, m);
  for (int c = 0; c < m; ++c)
    for (int a = 0; a < m; ++a) r.pc_directions(idx[a], c) = W(a, c);

  auto unit = [](int j) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[j] = 1.0;
    return e;
  };
  if (m == 1) {
    r.mode = ParameterMode::one_feature;
    r.num_params = 1;
    r.coefficients = unit(idx[0]);
    r.projection = unit(idx[0]);
  } else {
    const bool want_two = lambda[1] > options.second_pc_ratio * lambda[0];
    if (want_two && m == 2) {
      r.mode = ParameterMode::two_features;
      r.num_params = 2;
      r.coefficients.resize(4, 2);
      r.coefficients << unit(idx[0]), unit(idx[1]);
      r.projection = r.coefficients;
    } else {
      r.mode = want_two ? ParameterMode::two_pcs : ParameterMode::one_pc;
      r.num_params = want_two ? 2 : 1;
      r.coefficients = Eigen::MatrixXd::Zero(4, r.num_params);
      r.projection = Eigen::MatrixXd::Zero(4, r.num_params);
      for (int c = 0; c < r.num_params; ++c)
        for (int a = 0; a < m; ++a) {
          r.coefficients(idx[a], c) = sigma[a] * W(a, c);  // Δx = σ_j v_j Δy (eq. 4.7)
          r.projection(idx[a], c) = W(a, c) / sigma[a];    // y = vᵀ D⁻¹ x̂ (eq. 4.6)
        }
    }
  }
  r.scores = Xc * r.projection;
  r.score_min = r.scores.colwise().minCoeff().transpose();
  r.score_max = r.scores.colwise().maxCoeff().transpose();
  return r;
}

}  // namespace partsynth

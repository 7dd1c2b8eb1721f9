#pragma once
/// Relations between label pairs and their exploration parameters (thesis §4.3.3, eq. 4.6–4.7).
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "partsynth/graph/spatial_features.h"

namespace partsynth {

/// How a relation's 1–2 exploration parameters are derived from its features.
enum class ParameterMode {
  none,          ///< fewer than 2 edges or no feature with enough variance: not explorable
  one_feature,   ///< only one feature kept: it is the parameter (centered)
  one_pc,        ///< first principal component (λ2 ≤ λ1/2, or only one PC exists)
  two_pcs,       ///< first two principal components (λ2 > λ1/2)
  two_features,  ///< two PCs wanted but only two features kept: those features directly
};
const char* parameter_mode_name(ParameterMode mode);

/// One bottom-level adjacency edge of the collection that belongs to a relation.
/// The edge is oriented so that part p carries the relation's label_a (the smaller label index).
struct RelationEdge {
  int shape = -1;  ///< index of the shape in the collection
  int edge = -1;   ///< index of the adjacency edge in that shape's graph
  int part_p = -1, part_q = -1;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();  ///< (d_y, d_xz, θ, s), thesis §4.3.2
};

/// A relation R_lk (thesis §4.3.3) with its PCA and the scores of all its edges.
struct Relation {
  int label_a = -1, label_b = -1;  ///< label indices, label_a < label_b
  std::vector<RelationEdge> edges;

  Eigen::Vector4d mean = Eigen::Vector4d::Zero();        ///< x̄_lk
  Eigen::Vector4d variance = Eigen::Vector4d::Zero();    ///< per feature, n−1 (MATLAB var)
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();  ///< Table B.1's form, n−1
  std::array<bool, 4> kept{};                            ///< variance ≥ min_variance
  bool standardized = true;  ///< PCA of the correlation matrix (THESIS-NOTES 1) or raw covariance

  std::vector<double> pc_variances;  ///< eigenvalues over the kept features, descending
  Eigen::MatrixXd pc_directions;  ///< 4 × m eigenvectors in the (standardized) kept-feature space
  ParameterMode mode = ParameterMode::none;
  int num_params = 0;  ///< 0, 1 or 2
  /// 4 × num_params: Δx = coefficients · Δy (eq. 4.7); in feature units (σ_j·v_j when
  /// standardized).
  Eigen::MatrixXd coefficients;
  /// 4 × num_params: y = projectionᵀ (x − mean) (eq. 4.6). Rows of dropped features are zero.
  Eigen::MatrixXd projection;

  Eigen::MatrixXd scores;  ///< #edges × num_params, y of every edge
  Eigen::Vector4d feature_min = Eigen::Vector4d::Zero(), feature_max = Eigen::Vector4d::Zero();
  Eigen::VectorXd score_min, score_max;  ///< num_params each
  int edges_per_shape_min = 0,
      edges_per_shape_max = 0;  ///< A_min, A_max over all shapes (eq. 4.12)
  std::string note;             ///< why the relation is not explorable, or other fallbacks taken

  /// Scores of a feature vector: y = projectionᵀ (x − mean) (eq. 4.6).
  Eigen::VectorXd project(const Eigen::Vector4d& x) const;
  /// Feature change for a score change: Δx = coefficients · Δy (eq. 4.7).
  Eigen::Vector4d feature_change(const Eigen::VectorXd& dy) const;
  /// Clamp scores to [score_min, score_max] component-wise.
  Eigen::VectorXd clamp_scores(const Eigen::VectorXd& y) const;
  /// The scores at fractions of the collection's range: y_i = score_min_i + f_i (score_max_i −
  /// score_min_i), so 0 is the smallest score of an edge of the collection and 1 the largest (a
  /// slider position). `f` has num_params entries; fractions outside [0, 1] extrapolate.
  Eigen::VectorXd score_at_fraction(const Eigen::VectorXd& f) const;
  /// Clamp features to [feature_min, feature_max].
  Eigen::Vector4d clamp_features(const Eigen::Vector4d& x) const;
};

/// Options of the relation analysis (thesis §4.3.3 and docs/THESIS-NOTES.md).
struct RelationOptions {
  double min_variance = 0.005;   ///< features with smaller variance are dropped (thesis: 0.005)
  bool standardized = true;      ///< PCA on standardized features (THESIS-NOTES 1)
  double second_pc_ratio = 0.5;  ///< use a second PC when λ2 > ratio · λ1 (thesis: 1/2)
};

/// Fit the PCA of one relation from its edges (thesis §4.3.3). `edges_per_shape` holds
/// |A^i_lk| for every shape i of the collection (zeros included), giving A_min and A_max.
/// Never throws on degenerate data: a relation that cannot be explored gets mode none and a note.
Relation fit_relation(int label_a, int label_b, std::vector<RelationEdge> edges,
                      const std::vector<int>& edges_per_shape, const RelationOptions& options = {});

}  // namespace partsynth

#include "partsynth/param/relation.h"
#include "partsynth/param/relation_json.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

using namespace partsynth;

namespace {

/// n edges whose sample covariance (n−1) is exactly `cov` and whose mean is `mean`.
std::vector<RelationEdge> edges_with_covariance(const Eigen::Matrix4d& cov,
                                                const Eigen::Vector4d& mean, int n,
                                                unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::MatrixXd Z(n, 4);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 4; ++j) Z(i, j) = g(rng);
  Z = Z.rowwise() - Z.colwise().mean();
  Eigen::Matrix4d C = Z.transpose() * Z / double(n - 1);
  // Whiten exactly, then colour with cov's Cholesky factor.
  Eigen::Matrix4d Lw = C.llt().matrixL();
  Eigen::MatrixXd W = Lw.triangularView<Eigen::Lower>().solve(Z.transpose()).transpose();
  Eigen::Matrix4d L = cov.llt().matrixL();
  Eigen::MatrixXd X = (W * L.transpose()).rowwise() + mean.transpose();
  std::vector<RelationEdge> edges(n);
  for (int i = 0; i < n; ++i) {
    edges[i].shape = i;
    edges[i].x = X.row(i).transpose();
  }
  return edges;
}

}  // namespace

TEST(Relation, TableB1CorrelationEigenvaluesMatchTableB3) {
  // Table B.1 (chair test set, back–seat): the standardized PCA gives 1.5955 / 1.3038.
  Eigen::Matrix4d cov;
  cov << 0.0172, 0.0010, -0.0046, 0.0068,  //
      0.0010, 0.0086, 0.0039, -0.0014,     //
      -0.0046, 0.0039, 0.0102, 0.0013,     //
      0.0068, -0.0014, 0.0013, 0.0130;
  auto edges = edges_with_covariance(cov, Eigen::Vector4d(0.3, 0.1, 0.2, -0.1), 275);
  std::vector<int> per_shape(275, 1);
  Relation r = fit_relation(0, 1, edges, per_shape);
  ASSERT_EQ(r.pc_variances.size(), 4u);
  EXPECT_NEAR(r.pc_variances[0], 1.5955, 5e-4);
  EXPECT_NEAR(r.pc_variances[1], 1.3038, 5e-4);
  double sum = 0;
  for (double l : r.pc_variances) sum += l;
  EXPECT_NEAR(sum, 4.0, 1e-9);  // trace of a correlation matrix
  EXPECT_TRUE(r.kept[0] && r.kept[1] && r.kept[2] && r.kept[3]);
  EXPECT_EQ(r.mode, ParameterMode::two_pcs);  // 1.3038 > 1.5955 / 2
  EXPECT_NEAR((r.covariance - cov).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  // Coefficients are σ_j v_j: each column has norm² = Σ_j σ_j² v_j², and scores have variance λ.
  Eigen::VectorXd score_var =
      (r.scores.rowwise() - r.scores.colwise().mean()).colwise().squaredNorm() / double(274);
  EXPECT_NEAR(score_var[0], r.pc_variances[0], 1e-9);
  EXPECT_NEAR(score_var[1], r.pc_variances[1], 1e-9);
}

TEST(Relation, RawCovarianceModeUsesCovarianceEigenvalues) {
  Eigen::Matrix4d cov = Eigen::Vector4d(0.04, 0.01, 0.009, 0.006).asDiagonal();
  auto edges = edges_with_covariance(cov, Eigen::Vector4d::Zero(), 50);
  RelationOptions opt;
  opt.standardized = false;
  Relation r = fit_relation(0, 1, edges, std::vector<int>(50, 1), opt);
  ASSERT_EQ(r.pc_variances.size(), 4u);
  EXPECT_NEAR(r.pc_variances[0], 0.04, 1e-12);
  EXPECT_NEAR(r.pc_variances[1], 0.01, 1e-12);
  EXPECT_EQ(r.mode, ParameterMode::one_pc);  // 0.01 <= 0.04 / 2
  EXPECT_NEAR(std::abs(r.coefficients(0, 0)), 1.0, 1e-9);
}

TEST(Relation, DropsLowVarianceFeaturesAndUsesTwoFeaturesDirectly) {
  // Like the vases' neck–body relation: d_xz and θ hardly vary, d_y and s vary independently.
  Eigen::Matrix4d cov = Eigen::Vector4d(0.0109, 0.00001, 0.0011, 0.0516).asDiagonal();
  auto edges = edges_with_covariance(cov, Eigen::Vector4d(0.5, 0.0, 0.01, 0.2), 300);
  Relation r = fit_relation(1, 2, edges, std::vector<int>(300, 1));
  EXPECT_TRUE(r.kept[k_vertical]);
  EXPECT_FALSE(r.kept[k_horizontal]);
  EXPECT_FALSE(r.kept[k_angle]);
  EXPECT_TRUE(r.kept[k_scale]);
  EXPECT_EQ(r.mode, ParameterMode::two_features);  // λ = 1, 1 standardized: two wanted, two kept
  EXPECT_EQ(r.num_params, 2);
  // The parameters are the centered features themselves.
  EXPECT_NEAR(r.scores(5, 0), edges[5].x[0] - r.mean[0], 1e-12);
  EXPECT_NEAR(r.scores(5, 1), edges[5].x[3] - r.mean[3], 1e-12);
}

TEST(Relation, CorrelatedFeaturesLoadOnOnePrincipalComponent) {
  // Like legs–seat: horizontal distance and scale strongly negatively correlated.
  std::vector<RelationEdge> edges;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1), noise(-0.01, 0.01);
  for (int i = 0; i < 200; ++i) {
    const double t = u(rng);
    RelationEdge e;
    e.shape = i;
    e.x = Eigen::Vector4d(0.4 + noise(rng), 0.05 + 0.4 * t + noise(rng), 0.02,
                          0.3 - 0.6 * t + noise(rng));
    edges.push_back(e);
  }
  Relation r = fit_relation(0, 1, edges, std::vector<int>(200, 1));
  EXPECT_FALSE(r.kept[k_vertical]);
  EXPECT_FALSE(r.kept[k_angle]);
  EXPECT_EQ(r.mode, ParameterMode::one_pc);
  EXPECT_GT(r.pc_variances[0], 1.9);
  // Both features load on PC1 with opposite signs.
  EXPECT_LT(r.coefficients(k_horizontal, 0) * r.coefficients(k_scale, 0), 0.0);
}

TEST(Relation, ProjectAndFeatureChangeRoundTrip) {
  Eigen::Matrix4d cov;
  cov << 0.03, 0.01, 0, 0.02, 0.01, 0.02, 0, -0.01, 0, 0, 0.01, 0, 0.02, -0.01, 0, 0.05;
  auto edges = edges_with_covariance(cov, Eigen::Vector4d(0.1, 0.2, 0.3, 0.4), 80);
  Relation r = fit_relation(0, 1, edges, std::vector<int>(80, 2));
  ASSERT_GE(r.num_params, 1);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(r.num_params, 0.37);
  Eigen::Vector4d x = r.mean + r.feature_change(y);
  EXPECT_NEAR((r.project(x) - y).norm(), 0.0, 1e-9);
  EXPECT_EQ(r.edges_per_shape_min, 2);
  EXPECT_EQ(r.edges_per_shape_max, 2);
}

TEST(Relation, DegenerateInputsGiveModeNoneWithNoteNeverNaN) {
  RelationEdge e;
  e.x = Eigen::Vector4d(0.1, 0.2, 0.3, 0.4);
  Relation one = fit_relation(0, 1, {e}, {1, 0, 0});
  EXPECT_EQ(one.mode, ParameterMode::none);
  EXPECT_FALSE(one.note.empty());
  EXPECT_EQ(one.edges_per_shape_min, 0);
  EXPECT_EQ(one.edges_per_shape_max, 1);
  EXPECT_TRUE(one.mean.allFinite());
  Relation constant = fit_relation(0, 1, {e, e, e}, {3});
  EXPECT_EQ(constant.mode, ParameterMode::none);
  EXPECT_TRUE(constant.variance.allFinite());
  EXPECT_EQ(constant.project(e.x).size(), 0);
  Relation none = fit_relation(0, 1, {}, {});
  EXPECT_EQ(none.mode, ParameterMode::none);
}

// Found by fuzz_server_request (a 2-chair sample, clang's UBSan): a relation without parameters
// has #edges × 0 scores, and writing it took a row of the empty matrix (a null-pointer offset).
TEST(RelationJson, ARelationWithoutParametersWritesEmptyScores) {
  partsynth::Relation r;
  r.label_a = 0;
  r.label_b = 1;
  r.edges.resize(2);
  r.scores = Eigen::MatrixXd(2, 0);
  const nlohmann::json j = partsynth::relation_to_json(r);
  ASSERT_EQ(j["edges"].size(), 2u);
  EXPECT_TRUE(j["edges"][1]["y"].is_array());
  EXPECT_TRUE(j["edges"][1]["y"].empty());
}

TEST(Relation, ScoreAtFractionSpansTheCollectionsRange) {
  partsynth::Relation r;
  r.num_params = 2;
  r.score_min = Eigen::Vector2d(-1.0, 2.0);
  r.score_max = Eigen::Vector2d(3.0, 2.5);
  EXPECT_EQ(r.score_at_fraction(Eigen::Vector2d(0, 0)), r.score_min);
  EXPECT_EQ(r.score_at_fraction(Eigen::Vector2d(1, 1)), r.score_max);
  EXPECT_EQ(r.score_at_fraction(Eigen::Vector2d(0.25, 0.5)), Eigen::Vector2d(0.0, 2.25));
  EXPECT_EQ(r.score_at_fraction(Eigen::Vector2d(1.5, -1)), Eigen::Vector2d(5.0, 1.5));
}

#include "partsynth/geometry/kmeans.h"

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

/// Squared distances of every row of X to its nearest center; assignment written alongside.
double assign(const Eigen::MatrixXd& X, const Eigen::MatrixXd& C, Eigen::VectorXi& a,
              Eigen::VectorXd& d2) {
  double total = 0;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    int arg = 0;
    for (Eigen::Index c = 0; c < C.rows(); ++c) {
      const double d = (X.row(i) - C.row(c)).squaredNorm();
      if (d < best) {
        best = d;
        arg = static_cast<int>(c);
      }
    }
    a[i] = arg;
    d2[i] = best;
    total += best;
  }
  return total;
}

/// k-means++ seeding: each next center drawn with probability proportional to D².
Eigen::MatrixXd seed_centers(const Eigen::MatrixXd& X, int k, std::mt19937_64& rng) {
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd C(k, X.cols());
  std::uniform_int_distribution<Eigen::Index> pick(0, n - 1);
  C.row(0) = X.row(pick(rng));
  Eigen::VectorXd d2 = (X.rowwise() - C.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    const double sum = d2.sum();
    Eigen::Index chosen = 0;
    if (sum <= 0) {
      chosen = pick(rng);
    } else {
      double r = std::uniform_real_distribution<double>(0, sum)(rng);
      for (chosen = 0; chosen < n - 1; ++chosen) {
        r -= d2[chosen];
        if (r <= 0) break;
      }
    }
    C.row(c) = X.row(chosen);
    d2 = d2.cwiseMin((X.rowwise() - C.row(c)).rowwise().squaredNorm());
  }
  return C;
}

/// Number of distinct rows, capped at `cap` (k cannot exceed it without empty clusters).
int distinct_rows(const Eigen::MatrixXd& X, int cap) {
  std::vector<Eigen::Index> reps;
  for (Eigen::Index i = 0; i < X.rows() && static_cast<int>(reps.size()) < cap; ++i) {
    bool seen = false;
    for (Eigen::Index r : reps)
      if (X.row(i) == X.row(r)) {
        seen = true;
        break;
      }
    if (!seen) reps.push_back(i);
  }
  return static_cast<int>(reps.size());
}

}  // namespace

KMeansResult kmeans(const Eigen::MatrixXd& X, int k, const KMeansOptions& options) {
  if (X.rows() == 0) throw PreconditionError("k-means: no points to cluster");
  if (k < 1)
    throw PreconditionError("k-means: k must be at least 1 (got " + std::to_string(k) + ")");
  k = distinct_rows(X, k);
  std::mt19937_64 rng(options.seed);
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  Eigen::VectorXi a(X.rows());
  Eigen::VectorXd d2(X.rows());
  for (int restart = 0; restart < std::max(1, options.restarts); ++restart) {
    Eigen::MatrixXd C = seed_centers(X, k, rng);
    double inertia = assign(X, C, a, d2);
    for (int it = 0; it < options.max_iterations; ++it) {
      Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k, X.cols());
      Eigen::VectorXi count = Eigen::VectorXi::Zero(k);
      for (Eigen::Index i = 0; i < X.rows(); ++i) {
        sum.row(a[i]) += X.row(i);
        ++count[a[i]];
      }
      for (int c = 0; c < k; ++c) {
        if (count[c] > 0) {
          C.row(c) = sum.row(c) / count[c];
        } else {  // empty cluster: take the point farthest from its center
          Eigen::Index far = 0;
          d2.maxCoeff(&far);
          C.row(c) = X.row(far);
          d2[far] = 0;
        }
      }
      const Eigen::VectorXi previous = a;
      inertia = assign(X, C, a, d2);
      if (a == previous) break;
    }
    if (inertia < best.inertia) best = KMeansResult{a, C, inertia};
  }
  return best;
}

}  // namespace partsynth

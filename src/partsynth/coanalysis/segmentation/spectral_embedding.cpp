// Tested by tests/coanalysis/segmentation/ncuts_segmentation_test.cpp (through normalized-cuts
// segmentation).
#include "partsynth/coanalysis/segmentation/spectral_embedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Spectra/SymEigsShiftSolver.h>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

/// y = (A − σI)^-1 x through a sparse LDLᵀ factorization (the operator Spectra's
/// SymEigsShiftSolver expects).
class LdltShiftSolve {
 public:
  using Scalar = double;
  explicit LdltShiftSolve(const SpMat& A) : A_(A) {}
  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }
  void set_shift(double sigma) {
    SpMat I(A_.rows(), A_.cols());
    I.setIdentity();
    const SpMat M = A_ - sigma * I;
    ldlt_.compute(M);
    if (ldlt_.info() != Eigen::Success)
      throw NumericalError("normalized Laplacian: LDLT factorization failed");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, A_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, A_.rows());
    y.noalias() = ldlt_.solve(x);
  }

 private:
  const SpMat& A_;
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
};

/// L_sym of the induced subgraph, with its local degrees.
SpMat induced_laplacian(const AffinityGraph& g, const std::vector<int>& faces,
                        Eigen::VectorXd& degree) {
  const int m = static_cast<int>(faces.size());
  std::vector<int> local(g.n, -1);
  for (int i = 0; i < m; ++i) local[faces[i]] = i;
  degree = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    const int f = faces[i];
    for (int k = g.offset[f]; k < g.offset[f + 1]; ++k)
      if (local[g.nbr[k]] >= 0) degree[i] += g.w[k];
  }
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(m) * 4);
  for (int i = 0; i < m; ++i) {
    t.emplace_back(i, i, 1.0);
    if (degree[i] <= 0) continue;
    const int f = faces[i];
    for (int k = g.offset[f]; k < g.offset[f + 1]; ++k) {
      const int j = local[g.nbr[k]];
      if (j < 0 || degree[j] <= 0) continue;
      t.emplace_back(i, j, -g.w[k] / std::sqrt(degree[i] * degree[j]));
    }
  }
  SpMat L(m, m);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

}  // namespace

Eigen::MatrixXd smallest_eigenvectors(const AffinityGraph& g, const std::vector<int>& faces, int k,
                                      Eigen::VectorXd* eigenvalues) {
  const int m = static_cast<int>(faces.size());
  if (k < 1 || k > m)
    throw PreconditionError("smallest_eigenvectors: k must be in [1, " + std::to_string(m) +
                            "], got " + std::to_string(k));
  Eigen::VectorXd degree;
  const SpMat L = induced_laplacian(g, faces, degree);
  if (m <= 300 || k * 3 >= m) {
    const Eigen::MatrixXd dense = Eigen::MatrixXd(L);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(dense);
    if (eigenvalues) *eigenvalues = es.eigenvalues().head(k);
    return es.eigenvectors().leftCols(k);
  }
  const double sigma = -1e-6;
  Eigen::MatrixXd U;
  Eigen::VectorXd lambda;
  try {
    LdltShiftSolve op(L);
    const int ncv = std::min(m, std::max(2 * k + 1, 20));
    Spectra::SymEigsShiftSolver<LdltShiftSolve> eigs(op, k, ncv, sigma);
    eigs.init();
    eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-7, Spectra::SortRule::SmallestAlge);
    U = eigs.eigenvectors();
    lambda = eigs.eigenvalues();
  } catch (const std::exception&) {
    U.resize(m, 0);  // handled below like non-convergence
  }
  if (U.cols() < k || !U.array().isFinite().all()) {
    // Not converged: fall back to a dense solve only when small enough, else a smooth basis.
    Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(m, k);
    basis.col(0) = degree.cwiseSqrt();
    if (basis.col(0).norm() == 0) basis.col(0).setOnes();
    basis.col(0).normalize();
    for (int c = 0; c < std::min<int>(k, static_cast<int>(U.cols())); ++c)
      if (U.col(c).array().isFinite().all()) basis.col(c) = U.col(c);
    U = basis;
    lambda = Eigen::VectorXd::Zero(k);
  }
  // Sorted ascending by SmallestAlge already; keep k.
  if (eigenvalues) *eigenvalues = lambda.head(k);
  return U.leftCols(k);
}

Bisection fiedler_bisection(const AffinityGraph& g, const std::vector<int>& faces) {
  Bisection b;
  const int m = static_cast<int>(faces.size());
  if (m < 2) return b;
  std::vector<int> local(g.n, -1);
  for (int i = 0; i < m; ++i) local[faces[i]] = i;
  Eigen::VectorXd degree = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i)
    for (int k = g.offset[faces[i]]; k < g.offset[faces[i] + 1]; ++k)
      if (local[g.nbr[k]] >= 0) degree[i] += g.w[k];

  // A disconnected set splits between its components at no cost: largest component vs rest.
  {
    std::vector<int> comp(m, -1), stack, size;
    for (int s = 0; s < m; ++s) {
      if (comp[s] >= 0) continue;
      const int c = static_cast<int>(size.size());
      size.push_back(0);
      comp[s] = c;
      stack.assign(1, s);
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        ++size[c];
        for (int k = g.offset[faces[i]]; k < g.offset[faces[i] + 1]; ++k) {
          const int j = local[g.nbr[k]];
          if (j >= 0 && comp[j] < 0) comp[j] = c, stack.push_back(j);
        }
      }
    }
    if (size.size() > 1) {
      const int big = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
      b.ok = true;
      b.side.resize(m);
      for (int i = 0; i < m; ++i) b.side[i] = comp[i] == big ? 0 : 1;
      b.ncut = 0;
      return b;
    }
  }
  Eigen::VectorXd v;
  const Eigen::MatrixXd U = smallest_eigenvectors(g, faces, 2);
  v = U.col(1);
  for (int i = 0; i < m; ++i) v[i] = degree[i] > 0 ? v[i] / std::sqrt(degree[i]) : 0.0;
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return v[a] < v[c]; });

  // Sweep: move faces into A in order; track cut(A, B) and vol(A).
  const double vol_total = degree.sum();
  std::vector<char> in_a(m, 0);
  double cut = 0, vol_a = 0;
  double best = std::numeric_limits<double>::infinity();
  int best_at = 0;  // A = order[0..best_at]
  for (int t = 0; t + 1 < m; ++t) {
    const int i = order[t];
    in_a[i] = 1;
    vol_a += degree[i];
    for (int k = g.offset[faces[i]]; k < g.offset[faces[i] + 1]; ++k) {
      const int j = local[g.nbr[k]];
      if (j < 0 || j == i) continue;
      cut += in_a[j] ? -g.w[k] : g.w[k];
    }
    const double vol_b = vol_total - vol_a;
    double ncut;
    if (vol_a <= 0 || vol_b <= 0)
      ncut = cut <= 1e-300 ? 0.0 : std::numeric_limits<double>::max();
    else
      ncut = std::max(cut, 0.0) / vol_a + std::max(cut, 0.0) / vol_b;
    if (ncut < best) {
      best = ncut;
      best_at = t;
    }
  }
  b.ok = true;
  b.side.assign(m, 1);
  for (int t = 0; t <= best_at; ++t) b.side[order[t]] = 0;
  b.ncut = std::isfinite(best) ? best : 0.0;
  return b;
}

}  // namespace partsynth

#include "partsynth/coanalysis/clustering/neighbor_graph.h"

#include <tbb/parallel_for.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <nanoflann.hpp>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {

Eigen::MatrixXd principal_projection(const Eigen::MatrixXd& X, int dims) {
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const Eigen::MatrixXd C = X.rowwise() - mean;
  if (dims >= X.cols()) return C;
  const Eigen::MatrixXd cov = C.transpose() * C;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  // Eigen sorts ascending: the principal axes are the last columns.
  return C * eig.eigenvectors().rightCols(dims);
}

NeighborGraph nearest_neighbors(const Eigen::MatrixXd& embedding, const NodeDistance& distance,
                                const NeighborSearchOptions& options) {
  if (options.neighbors < 1) throw PreconditionError("neighbour search: neighbors must be >= 1");
  if (options.candidates < options.neighbors)
    throw PreconditionError("neighbour search: candidates (" + std::to_string(options.candidates) +
                            ") must be >= neighbors (" + std::to_string(options.neighbors) + ")");
  if (options.embedding_dims < 1)
    throw PreconditionError("neighbour search: embedding dims must be >= 1");
  const int n = static_cast<int>(embedding.rows());
  NeighborGraph g;
  g.neighbors.resize(static_cast<size_t>(n));
  const size_t keep = static_cast<size_t>(std::min(options.neighbors, std::max(n - 1, 0)));
  const auto finish = [&](int i, std::vector<Neighbor>& list) {
    std::sort(list.begin(), list.end(), [](const Neighbor& a, const Neighbor& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.node < b.node);
    });
    if (list.size() > keep) list.resize(keep);
    g.neighbors[static_cast<size_t>(i)] = std::move(list);
  };
  if (n - 1 <= options.candidates) {
    tbb::parallel_for(0, n, [&](int i) {
      std::vector<Neighbor> list;
      for (int j = 0; j < n; ++j)
        if (j != i) list.push_back({j, distance(i, j)});
      finish(i, list);
    });
    return g;
  }
  const Eigen::MatrixXd Y = principal_projection(embedding, options.embedding_dims);
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd, -1>;
  const Tree tree(static_cast<size_t>(Y.cols()), std::cref(Y), 16);
  const size_t want = static_cast<size_t>(options.candidates) + 1;  // the node itself comes back
  tbb::parallel_for(0, n, [&](int i) {
    std::vector<Eigen::Index> idx(want);
    std::vector<double> d2(want);
    const Eigen::VectorXd q = Y.row(i).transpose();
    tree.query(q.data(), want, idx.data(), d2.data());  // n > want: always `want` results
    std::vector<Neighbor> list;
    list.reserve(want);
    for (size_t c = 0; c < want; ++c) {
      const int j = static_cast<int>(idx[c]);
      if (j != i) list.push_back({j, distance(i, j)});
    }
    finish(i, list);
  });
  return g;
}

}  // namespace partsynth

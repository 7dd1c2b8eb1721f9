// Tested by tests/coanalysis/clustering/histogram_clustering_test.cpp (exact affinities of small
// distance matrices).
#include "partsynth/coanalysis/clustering/gaussian_affinity.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

struct Pair {
  int i, j;
  double d;
};

/// The graph's unordered pairs (i < j), each once.
std::vector<Pair> graph_pairs(const NeighborGraph& g) {
  std::vector<Pair> pairs;
  for (int i = 0; i < g.size(); ++i)
    for (const Neighbor& nb : g.neighbors[static_cast<size_t>(i)])
      pairs.push_back({std::min(i, nb.node), std::max(i, nb.node), nb.distance});
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); });
  pairs.erase(std::unique(pairs.begin(), pairs.end(),
                          [](const Pair& a, const Pair& b) { return a.i == b.i && a.j == b.j; }),
              pairs.end());
  return pairs;
}

template <class Kernel>
Eigen::SparseMatrix<double> symmetric_affinity(int n, const std::vector<Pair>& pairs,
                                               Kernel kernel) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(pairs.size() * 2);
  for (const Pair& p : pairs) {
    if (p.i == p.j) continue;
    const double a = kernel(p);
    t.emplace_back(p.i, p.j, a);
    t.emplace_back(p.j, p.i, a);
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace

Eigen::SparseMatrix<double> gaussian_affinity(const NeighborGraph& g) {
  const std::vector<Pair> pairs = graph_pairs(g);
  double sum = 0, sum2 = 0;
  for (const Pair& p : pairs) sum += p.d, sum2 += p.d * p.d;
  const double count = static_cast<double>(pairs.size());
  double var = 0;
  if (pairs.size() > 1)
    var = std::max(0.0, (sum2 - count * (sum / count) * (sum / count)) / (count - 1));
  return symmetric_affinity(g.size(), pairs, [&](const Pair& p) {
    return var > 1e-300 ? std::exp(-p.d / (2.0 * var)) : 1.0;
  });
}

Eigen::SparseMatrix<double> local_scaling_affinity(const NeighborGraph& g, int neighbors) {
  if (neighbors < 1) throw PreconditionError("local scaling affinity: neighbors must be >= 1");
  std::vector<double> sigma(static_cast<size_t>(g.size()), 1e-12);
  for (int i = 0; i < g.size(); ++i) {
    const auto& list = g.neighbors[static_cast<size_t>(i)];
    if (list.empty()) continue;
    const size_t k = std::min(list.size(), static_cast<size_t>(neighbors)) - 1;
    sigma[static_cast<size_t>(i)] = std::max(list[k].distance, 1e-12);
  }
  return symmetric_affinity(g.size(), graph_pairs(g), [&](const Pair& p) {
    return std::exp(-p.d * p.d /
                    (sigma[static_cast<size_t>(p.i)] * sigma[static_cast<size_t>(p.j)]));
  });
}

}  // namespace partsynth

#include "partsynth/coanalysis/clustering/supported_clusters.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {

int required_support(int num_shapes, double share) {
  const int floor = num_shapes >= 10 ? 3 : num_shapes >= 4 ? 2 : 1;
  return std::max(floor, static_cast<int>(std::ceil(share * num_shapes - 1e-9)));
}

Eigen::VectorXi supported_clusters(const Eigen::MatrixXd& U_in,
                                   const std::vector<SupportNode>& nodes, int num_shapes, int k,
                                   const SupportOptions& options,
                                   const KMeansOptions& kmeans_options) {
  const Eigen::Index n = U_in.rows();
  if (k < 1) throw PreconditionError("segment clustering: the number of clusters must be >= 1");
  if (static_cast<Eigen::Index>(nodes.size()) != n)
    throw PreconditionError("segment clustering: " + std::to_string(nodes.size()) + " nodes for " +
                            std::to_string(n) + " embedded rows");
  if (n == 0) return Eigen::VectorXi();
  Eigen::MatrixXd U = U_in;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double len = U.row(i).norm();
    if (len > 1e-12)
      U.row(i) /= len;
    else
      U.row(i).setZero();
  }
  std::vector<int> active;
  for (Eigen::Index i = 0; i < n; ++i)
    if (nodes[static_cast<size_t>(i)].area_share >= options.small_segment_share)
      active.push_back(static_cast<int>(i));
  if (static_cast<int>(active.size()) < k) {
    active.resize(static_cast<size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) active[static_cast<size_t>(i)] = static_cast<int>(i);
  }
  const int need = required_support(num_shapes, options.min_shape_share);
  Eigen::MatrixXd centers;
  std::vector<char> supported;
  for (int round = 0;; ++round) {
    Eigen::MatrixXd X(static_cast<Eigen::Index>(active.size()), U.cols());
    for (size_t a = 0; a < active.size(); ++a)
      X.row(static_cast<Eigen::Index>(a)) = U.row(active[a]);
    const KMeansResult km = kmeans(X, k, kmeans_options);
    const Eigen::Index kk = km.centers.rows();
    std::vector<std::set<int>> shapes(static_cast<size_t>(kk));
    for (size_t a = 0; a < active.size(); ++a)
      shapes[static_cast<size_t>(km.assignment[static_cast<Eigen::Index>(a)])].insert(
          nodes[static_cast<size_t>(active[a])].shape);
    std::vector<char> ok(static_cast<size_t>(kk));
    bool all_ok = true;
    for (Eigen::Index c = 0; c < kk; ++c) {
      ok[static_cast<size_t>(c)] = static_cast<int>(shapes[static_cast<size_t>(c)].size()) >= need;
      all_ok = all_ok && ok[static_cast<size_t>(c)];
    }
    std::vector<int> rest;
    for (size_t a = 0; a < active.size(); ++a)
      if (ok[static_cast<size_t>(km.assignment[static_cast<Eigen::Index>(a)])])
        rest.push_back(active[a]);
    const bool keep = round == 0 || std::count(ok.begin(), ok.end(), 1) > 0;
    if (keep) centers = km.centers, supported = ok;
    if (all_ok || round + 1 >= options.rounds || static_cast<int>(rest.size()) < k) break;
    active = std::move(rest);
  }
  // No cluster is supported (e.g. every shape is unlike every other): keep them all.
  if (std::count(supported.begin(), supported.end(), 1) == 0)
    std::fill(supported.begin(), supported.end(), 1);
  Eigen::VectorXi labels(n);
  std::vector<int> remap(static_cast<size_t>(centers.rows()), -1);
  int next = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    int best = -1;
    double best_d = 0;
    for (Eigen::Index c = 0; c < centers.rows(); ++c) {
      if (!supported[static_cast<size_t>(c)]) continue;
      const double d = (U.row(i) - centers.row(c)).squaredNorm();
      if (best < 0 || d < best_d) best = static_cast<int>(c), best_d = d;
    }
    int& m = remap[static_cast<size_t>(best)];
    if (m < 0) m = next++;
    labels[i] = m;
  }
  return labels;
}

}  // namespace partsynth

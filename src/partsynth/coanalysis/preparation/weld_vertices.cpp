// Tested by tests/coanalysis/preparation/prepare_shape_test.cpp (one step of prepare_shape).
#include "partsynth/coanalysis/preparation/weld_vertices.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <numeric>
#include <vector>

#include "partsynth/geometry/point_kd_tree.h"

namespace partsynth {
namespace {

int find_root(std::vector<int>& p, int x) {
  while (p[static_cast<size_t>(x)] != x) {
    p[static_cast<size_t>(x)] = p[static_cast<size_t>(p[static_cast<size_t>(x)])];
    x = p[static_cast<size_t>(x)];
  }
  return x;
}

/// Indices of the vertices some face uses, ascending.
std::vector<int> used_vertices(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::vector<char> used(static_cast<size_t>(V.rows()), 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) used[static_cast<size_t>(F.data()[i])] = 1;
  std::vector<int> ids;
  for (int v = 0; v < V.rows(); ++v)
    if (used[static_cast<size_t>(v)]) ids.push_back(v);
  return ids;
}

}  // namespace

double weld_tolerance(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double relative) {
  const std::vector<int> ids = used_vertices(V, F);
  if (ids.empty()) return 0;
  Eigen::RowVector3d lo = V.row(ids[0]), hi = lo;
  for (int v : ids) lo = lo.cwiseMin(V.row(v)), hi = hi.cwiseMax(V.row(v));
  return relative * (hi - lo).norm();
}

WeldResult weld_vertices(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double tolerance) {
  WeldResult out;
  out.vertex_map = Eigen::VectorXi::Constant(V.rows(), -1);
  const std::vector<int> ids = used_vertices(V, F);
  const int n = static_cast<int>(ids.size());
  if (n == 0) {
    out.V.resize(0, 3);
    return out;
  }
  // Exact copies first (the bulk of a polygon soup): sort by position, then by index.
  // Sorting 64-bit hashes of the coordinates' bits is several times faster than sorting the
  // coordinates; equal hashes are then split by exact position (collisions are only rare).
  std::vector<std::pair<uint64_t, int>> key(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int v = ids[static_cast<size_t>(i)];
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int k = 0; k < 3; ++k) {
      double x = V(v, k);
      if (x == 0) x = 0;  // -0.0 and 0.0 are the same position
      uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      h = (h ^ bits) * 0xBF58476D1CE4E5B9ull;
      h ^= h >> 31;
    }
    key[static_cast<size_t>(i)] = {h, i};
  }
  std::sort(key.begin(), key.end());
  auto pos = [&](int i) { return V.row(ids[static_cast<size_t>(i)]); };
  std::vector<int> unique_of(static_cast<size_t>(n), -1);  // per used vertex: its exact-copy group
  std::vector<int> group_rep;                              // per group: its lowest used index
  for (size_t r = 0; r < key.size();) {
    size_t e = r;
    while (e < key.size() && key[e].first == key[r].first) ++e;
    const int first_group = static_cast<int>(group_rep.size());
    for (size_t t = r; t < e; ++t) {  // ascending index within the run
      const int i = key[t].second;
      int g = first_group;
      while (g < static_cast<int>(group_rep.size()) &&
             pos(group_rep[static_cast<size_t>(g)]) != pos(i))
        ++g;
      if (g == static_cast<int>(group_rep.size())) group_rep.push_back(i);
      unique_of[static_cast<size_t>(i)] = g;
    }
    r = e;
  }
  // Number the groups by their lowest index, so that union by minimum keeps the lowest index.
  const int m = static_cast<int>(group_rep.size());
  std::vector<int> by_rep(static_cast<size_t>(m));
  std::iota(by_rep.begin(), by_rep.end(), 0);
  std::sort(by_rep.begin(), by_rep.end(), [&](int a, int b) {
    return group_rep[static_cast<size_t>(a)] < group_rep[static_cast<size_t>(b)];
  });
  std::vector<int> rank(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) rank[static_cast<size_t>(by_rep[static_cast<size_t>(k)])] = k;
  Eigen::MatrixXd Q(m, 3);
  for (int k = 0; k < m; ++k)
    Q.row(k) = pos(group_rep[static_cast<size_t>(by_rep[static_cast<size_t>(k)])]);
  std::vector<int> parent(static_cast<size_t>(m));
  std::iota(parent.begin(), parent.end(), 0);
  if (tolerance > 0 && m > 1) {
    const PointKdTree tree(Q);
    std::vector<int> found;
    for (int k = 0; k < m; ++k) {
      const Eigen::Vector3d q = Q.row(k);
      tree.within(q, tolerance, found);
      for (const int j : found) {
        if (j == k) continue;
        const int a = find_root(parent, k), b = find_root(parent, j);
        if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
      }
    }
  }
  // Roots are the lowest group of their class; number the classes in that order.
  std::vector<int> working(static_cast<size_t>(m), -1);
  int next = 0;
  for (int k = 0; k < m; ++k)
    if (find_root(parent, k) == k) working[static_cast<size_t>(k)] = next++;
  out.V.resize(next, 3);
  for (int k = 0; k < m; ++k)
    if (working[static_cast<size_t>(k)] >= 0) out.V.row(working[static_cast<size_t>(k)]) = Q.row(k);
  for (int i = 0; i < n; ++i) {
    const int k = rank[static_cast<size_t>(unique_of[static_cast<size_t>(i)])];
    out.vertex_map[ids[static_cast<size_t>(i)]] =
        working[static_cast<size_t>(find_root(parent, k))];
  }
  out.welded = n - next;
  return out;
}

}  // namespace partsynth

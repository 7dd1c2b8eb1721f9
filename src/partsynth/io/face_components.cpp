#include "partsynth/io/face_components.h"

#include <numeric>
#include <vector>

namespace partsynth {
namespace {
int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
}  // namespace

Eigen::VectorXi face_components(const Eigen::MatrixXi& F, int num_vertices) {
  std::vector<int> parent(static_cast<size_t>(num_vertices));
  std::iota(parent.begin(), parent.end(), 0);
  const int nf = static_cast<int>(F.rows());
  for (int f = 0; f < nf; ++f) {
    int a = find_root(parent, F(f, 0));
    for (int k = 1; k < 3; ++k) {
      int b = find_root(parent, F(f, k));
      if (a != b) {
        if (b < a) std::swap(a, b);
        parent[b] = a;
      }
    }
  }
  std::vector<int> id(static_cast<size_t>(num_vertices), -1);
  Eigen::VectorXi out(nf);
  int next = 0;
  for (int f = 0; f < nf; ++f) {
    int r = find_root(parent, F(f, 0));
    if (id[r] < 0) id[r] = next++;
    out[f] = id[r];
  }
  return out;
}

}  // namespace partsynth

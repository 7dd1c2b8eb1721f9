// Tested by tests/coanalysis/preparation/prepare_shape_test.cpp (one step of prepare_shape).
#include "partsynth/coanalysis/preparation/degenerate_faces.h"

#include <algorithm>
#include <array>
#include <numeric>

#include <Eigen/Geometry>

namespace partsynth {

SetAsideFaces find_set_aside_faces(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   double rel_area) {
  SetAsideFaces out;
  const int nf = static_cast<int>(F.rows());
  out.twin.assign(static_cast<size_t>(nf), -1);
  double diag2 = 0;
  if (V.rows() > 0) diag2 = (V.colwise().maxCoeff() - V.colwise().minCoeff()).squaredNorm();
  const double area_eps = rel_area * diag2;
  std::vector<char> degenerate(static_cast<size_t>(nf), 0);
  std::vector<std::array<int, 4>> keys;  // sorted triple + face, for the non-degenerate faces
  keys.reserve(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    bool d = a == b || b == c || a == c;
    if (!d) {
      const Eigen::Vector3d e1 = V.row(b) - V.row(a), e2 = V.row(c) - V.row(a);
      d = !(0.5 * e1.cross(e2).norm() > area_eps);
    }
    if (d) {
      degenerate[static_cast<size_t>(f)] = 1;
      continue;
    }
    std::array<int, 4> k{a, b, c, f};
    std::sort(k.begin(), k.begin() + 3);
    keys.push_back(k);
  }
  // Sorting by (triple, face) puts the first occurrence of every triple first in its run.
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i][0] == keys[i - 1][0] && keys[i][1] == keys[i - 1][1] &&
        keys[i][2] == keys[i - 1][2]) {
      const int first = out.twin[static_cast<size_t>(keys[i - 1][3])] >= 0
                            ? out.twin[static_cast<size_t>(keys[i - 1][3])]
                            : keys[i - 1][3];
      out.twin[static_cast<size_t>(keys[i][3])] = first;
    }
  for (int f = 0; f < nf; ++f) {
    if (degenerate[static_cast<size_t>(f)])
      out.degenerate.push_back(f);
    else if (out.twin[static_cast<size_t>(f)] >= 0)
      out.duplicate.push_back(f);
    else
      out.kept.push_back(f);
  }
  return out;
}

}  // namespace partsynth

// Tested by tests/coanalysis/preparation/prepare_shape_test.cpp (one step of prepare_shape).
#include "partsynth/coanalysis/preparation/orient_faces.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace partsynth {
namespace {

/// One half-edge: the undirected key (lo, hi), its face and whether the face runs lo -> hi.
struct HalfEdge {
  int lo, hi, face;
  bool forward;
  bool operator<(const HalfEdge& o) const {
    return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : face < o.face;
  }
};

}  // namespace

OrientResult orient_faces(const Eigen::MatrixXd& V, Eigen::MatrixXi& F) {
  OrientResult out;
  const int nf = static_cast<int>(F.rows());
  if (nf == 0) return out;
  std::vector<HalfEdge> h;
  h.reserve(static_cast<size_t>(nf) * 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      h.push_back({std::min(a, b), std::max(a, b), f, a < b});
    }
  std::sort(h.begin(), h.end());
  // Manifold neighbours: (other face, same direction along the shared edge?) per face slot.
  std::vector<std::array<int, 3>> nbr(static_cast<size_t>(nf), {-1, -1, -1});
  std::vector<std::array<char, 3>> same(static_cast<size_t>(nf), {0, 0, 0});
  std::vector<char> open(static_cast<size_t>(nf), 0);  // face touches a boundary/non-manifold edge
  std::vector<int> slots(static_cast<size_t>(nf), 0);
  for (size_t i = 0; i < h.size();) {
    size_t j = i;
    while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) ++j;
    if (j - i == 2 && h[i].face != h[i + 1].face) {
      const HalfEdge &x = h[i], &y = h[i + 1];
      const bool s = x.forward == y.forward;
      auto link = [&](int f, int g) {
        const size_t k = static_cast<size_t>(slots[static_cast<size_t>(f)]++);
        nbr[static_cast<size_t>(f)][k] = g;
        same[static_cast<size_t>(f)][k] = s;
      };
      link(x.face, y.face);
      link(y.face, x.face);
    } else {
      for (size_t k = i; k < j; ++k) open[static_cast<size_t>(h[k].face)] = 1;
    }
    i = j;
  }
  std::vector<int8_t> sign(static_cast<size_t>(nf), 0);  // +1 keep, −1 reverse
  std::vector<int> queue, patch;
  for (int seed = 0; seed < nf; ++seed) {
    if (sign[static_cast<size_t>(seed)] != 0) continue;
    ++out.patches;
    patch.clear();
    queue.assign(1, seed);
    sign[static_cast<size_t>(seed)] = 1;
    bool conflict = false, closed = true;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      patch.push_back(f);
      if (open[static_cast<size_t>(f)]) closed = false;
      for (int k = 0; k < 3; ++k) {
        const int g = nbr[static_cast<size_t>(f)][static_cast<size_t>(k)];
        if (g < 0) continue;
        // Same direction along the shared edge means one of the two must be reversed.
        const int8_t want = same[static_cast<size_t>(f)][static_cast<size_t>(k)]
                                ? static_cast<int8_t>(-sign[static_cast<size_t>(f)])
                                : sign[static_cast<size_t>(f)];
        if (sign[static_cast<size_t>(g)] == 0) {
          sign[static_cast<size_t>(g)] = want;
          queue.push_back(g);
        } else if (sign[static_cast<size_t>(g)] != want) {
          conflict = true;
        }
      }
    }
    if (conflict) ++out.conflicts;
    if (closed && !conflict) ++out.closed_patches;
    // Reverse the smaller area; turn a consistently closed patch outward.
    double keep = 0, reverse = 0, volume6 = 0;
    for (int f : patch) {
      const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      const double area = (b - a).cross(c - a).norm();
      (sign[static_cast<size_t>(f)] > 0 ? keep : reverse) += area;
      volume6 += sign[static_cast<size_t>(f)] * a.dot(b.cross(c));
    }
    bool invert = reverse > keep;
    if (closed && !conflict) invert = volume6 < 0;
    for (int f : patch) {
      const bool flip = (sign[static_cast<size_t>(f)] < 0) != invert;
      if (!flip) continue;
      std::swap(F(f, 1), F(f, 2));
      ++out.faces_flipped;
    }
  }
  return out;
}

}  // namespace partsynth

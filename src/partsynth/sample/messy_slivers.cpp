// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void split_sliver_edges(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const int nf = m.num_faces();
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F[static_cast<size_t>(f)][static_cast<size_t>(k)],
                b = m.F[static_cast<size_t>(f)][static_cast<size_t>((k + 1) % 3)];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<char> touched(static_cast<size_t>(nf), 0);
  for (int f = 0; f < nf; ++f) {
    if (!rng.chance(in.sliver_edge_share) || touched[static_cast<size_t>(f)]) continue;
    // Longest edge of f.
    int best = 0;
    double len = -1;
    for (int k = 0; k < 3; ++k) {
      const double l =
          (m.V[static_cast<size_t>(m.F[static_cast<size_t>(f)][static_cast<size_t>(k)])] -
           m.V[static_cast<size_t>(m.F[static_cast<size_t>(f)][static_cast<size_t>((k + 1) % 3)])])
              .norm();
      if (l > len) len = l, best = k;
    }
    const int a0 = m.F[static_cast<size_t>(f)][static_cast<size_t>(best)],
              b0 = m.F[static_cast<size_t>(f)][static_cast<size_t>((best + 1) % 3)];
    const int a = std::min(a0, b0), b = std::max(a0, b0);
    const std::vector<int>& on_edge = by_edge[{a, b}];
    bool free = true;
    for (int g : on_edge) free = free && !touched[static_cast<size_t>(g)];
    if (!free) continue;
    const int points = rng.integer(4, 8);
    std::vector<int> along;  // from a to b, exclusive
    for (int i = 1; i <= points; ++i) {
      const double t = static_cast<double>(i) / (points + 1);
      along.push_back(
          m.add_vertex((1 - t) * m.V[static_cast<size_t>(a)] + t * m.V[static_cast<size_t>(b)]));
    }
    for (int g : on_edge) {
      touched[static_cast<size_t>(g)] = 1;
      const std::array<int, 3> t = m.F[static_cast<size_t>(g)];
      int k = 0;
      while (!((t[static_cast<size_t>(k)] == a && t[static_cast<size_t>((k + 1) % 3)] == b) ||
               (t[static_cast<size_t>(k)] == b && t[static_cast<size_t>((k + 1) % 3)] == a)))
        ++k;
      const int x = t[static_cast<size_t>(k)], y = t[static_cast<size_t>((k + 1) % 3)],
                c = t[static_cast<size_t>((k + 2) % 3)];
      std::vector<int> chain{x};
      if (x == a)
        chain.insert(chain.end(), along.begin(), along.end());
      else
        chain.insert(chain.end(), along.rbegin(), along.rend());
      chain.push_back(y);
      m.F[static_cast<size_t>(g)] = {chain[0], chain[1], c};
      for (size_t i = 1; i + 1 < chain.size(); ++i)
        m.add_face(chain[i], chain[i + 1], c, m.label[static_cast<size_t>(g)],
                   m.component[static_cast<size_t>(g)]);
      r.counts["slivers"] += static_cast<int>(chain.size()) - 1;
    }
  }
}

}  // namespace partsynth::sample

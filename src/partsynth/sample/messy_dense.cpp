// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <algorithm>
#include <map>
#include <utility>
#include <vector>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {
namespace {

/// Split every face of `faces` into four by its edge midpoints (shared among these faces);
/// returns the faces of the result (the originals, replaced in place, and the new ones).
std::vector<int> subdivide(MessyMesh& m, const std::vector<int>& faces) {
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    auto it = mid.find(key);
    if (it == mid.end())
      it = mid.emplace(key, m.add_vertex(
                                0.5 * (m.V[static_cast<size_t>(a)] + m.V[static_cast<size_t>(b)])))
               .first;
    return it->second;
  };
  std::vector<int> out;
  for (int f : faces) {
    const auto [a, b, c] = m.F[static_cast<size_t>(f)];
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    const int label = m.label[static_cast<size_t>(f)], comp = m.component[static_cast<size_t>(f)];
    m.F[static_cast<size_t>(f)] = {a, ab, ca};
    out.push_back(f);
    for (const std::array<int, 3>& t :
         {std::array<int, 3>{ab, b, bc}, std::array<int, 3>{ca, bc, c},
          std::array<int, 3>{ab, bc, ca}}) {
      m.add_face(t[0], t[1], t[2], label, comp);
      out.push_back(m.num_faces() - 1);
    }
  }
  return out;
}

}  // namespace

void subdivide_dense_patches(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  for (int p = 0; p < in.dense_patches; ++p) {
    const int nf = m.num_faces();
    if (nf == 0) return;
    const int seed = rng.integer(0, nf - 1);
    const int comp = m.component[static_cast<size_t>(seed)];
    if (m.removed[static_cast<size_t>(comp)]) continue;
    const std::vector<int> faces = m.faces_of(comp);
    std::map<int, std::vector<int>> by_vertex;
    for (int f : faces)
      for (int v : m.F[static_cast<size_t>(f)]) by_vertex[v].push_back(f);
    const size_t limit = std::clamp<size_t>(static_cast<size_t>(nf) / 50, 3, 60);
    std::vector<int> patch{seed};
    std::map<int, char> seen{{seed, 1}};
    for (size_t q = 0; q < patch.size() && patch.size() < limit; ++q)
      for (int v : m.F[static_cast<size_t>(patch[q])])
        for (int g : by_vertex[v])
          if (patch.size() < limit && seen.emplace(g, 1).second) patch.push_back(g);
    const std::vector<int> once = subdivide(m, patch);
    subdivide(m, once);
    r.counts["dense"] += static_cast<int>(patch.size());
  }
}

}  // namespace partsynth::sample

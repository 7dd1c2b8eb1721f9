// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <algorithm>
#include <map>
#include <vector>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void add_internal_faces(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const std::vector<std::vector<int>> by_component = faces_by_component(m);
  for (const int c : pick_components(m, rng, 12, in.internal_probability)) {
    const std::vector<int>& faces = by_component[static_cast<size_t>(c)];
    // Patch: breadth-first over shared vertices from a random face, up to a quarter of the faces.
    std::map<int, std::vector<int>> by_vertex;
    for (int f : faces)
      for (int v : m.F[static_cast<size_t>(f)]) by_vertex[v].push_back(f);
    const size_t limit = std::max<size_t>(4, faces.size() / 4);
    std::vector<int> patch{
        faces[static_cast<size_t>(rng.integer(0, static_cast<int>(faces.size()) - 1))]};
    std::map<int, char> in_patch{{patch[0], 1}};
    for (size_t q = 0; q < patch.size() && patch.size() < limit; ++q)
      for (int v : m.F[static_cast<size_t>(patch[q])])
        for (int g : by_vertex[v])
          if (patch.size() < limit && in_patch.emplace(g, 1).second) patch.push_back(g);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& [v, fs] : by_vertex) centre += m.V[static_cast<size_t>(v)];
    centre /= static_cast<double>(by_vertex.size());
    std::map<int, int> copy;
    auto shrunk = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
      return centre + 0.8 * (p - centre);
    };
    for (int f : patch) {
      const int a = copy_corner(m, f, 0, copy, shrunk), b = copy_corner(m, f, 1, copy, shrunk),
                d = copy_corner(m, f, 2, copy, shrunk);
      m.add_face(a, d, b, m.label[static_cast<size_t>(f)], c);  // reversed
    }
    r.counts["internal"] += static_cast<int>(patch.size());
  }
}

}  // namespace partsynth::sample

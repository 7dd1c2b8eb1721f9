// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <map>
#include <vector>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void unweld_seams(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const std::vector<std::vector<int>> by_component = faces_by_component(m);
  for (size_t c = 0; c < by_component.size(); ++c) {
    const std::vector<int>& faces = by_component[c];
    if (m.removed[c] || faces.empty()) continue;
    const bool seam = rng.chance(in.seam_probability);
    const bool soup = rng.chance(in.soup_probability);
    if (seam) {
      Eigen::Vector3d n(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1));
      if (n.norm() < 1e-9) n = Eigen::Vector3d::UnitX();
      n.normalize();
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (int f : faces) centre += m.centroid(f);
      centre /= static_cast<double>(faces.size());
      std::map<int, char> negative_side;  // vertices used by faces on the negative side
      std::vector<int> positive;
      for (int f : faces) {
        if ((m.centroid(f) - centre).dot(n) > 0)
          positive.push_back(f);
        else
          for (int v : m.F[static_cast<size_t>(f)]) negative_side[v] = 1;
      }
      std::map<int, int> copy;
      for (int f : positive)
        for (int& v : m.F[static_cast<size_t>(f)]) {
          if (!negative_side.count(v)) continue;
          auto it = copy.find(v);
          if (it == copy.end())
            it = copy.emplace(v, m.add_vertex(m.V[static_cast<size_t>(v)])).first;
          v = it->second;
        }
      if (!copy.empty()) {
        r.counts["seams"] += 1;
        r.counts["duplicated-vertices"] += static_cast<int>(copy.size());
      }
    }
    if (soup) {
      std::map<int, char> used;
      for (int f : faces)
        for (int& v : m.F[static_cast<size_t>(f)]) {
          if (used.emplace(v, 1).second) continue;  // the first use keeps the vertex
          v = m.add_vertex(m.V[static_cast<size_t>(v)]);
          r.counts["duplicated-vertices"] += 1;
        }
      r.counts["soup-components"] += 1;
    }
  }
}

}  // namespace partsynth::sample

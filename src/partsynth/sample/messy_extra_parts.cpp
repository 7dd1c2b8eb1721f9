// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <limits>
#include <map>
#include <vector>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

namespace {

Eigen::Vector3d component_centre(const MessyMesh& m, const std::vector<int>& faces) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int f : faces) s += m.centroid(f);
  return faces.empty() ? s : Eigen::Vector3d(s / static_cast<double>(faces.size()));
}

}  // namespace

void add_extra_part(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  if (!rng.chance(in.extra_part_probability)) return;
  const std::vector<std::vector<int>> repeated = repeated_label_components(m);
  if (repeated.empty()) return;
  const auto& comps =
      repeated[static_cast<size_t>(rng.integer(0, static_cast<int>(repeated.size()) - 1))];
  const int a = comps[static_cast<size_t>(rng.integer(0, static_cast<int>(comps.size()) - 1))];
  const std::vector<int> fa = m.faces_of(a);
  const Eigen::Vector3d ca = component_centre(m, fa);
  Eigen::Vector3d cb = ca;
  double best = std::numeric_limits<double>::infinity();
  for (int b : comps) {
    if (b == a) continue;
    const Eigen::Vector3d c = component_centre(m, m.faces_of(b));
    if ((c - ca).squaredNorm() < best) best = (c - ca).squaredNorm(), cb = c;
  }
  const Eigen::Vector3d shift = 0.5 * (cb - ca);
  const int copy = m.add_component(m.component_names[static_cast<size_t>(a)] + "_extra");
  std::map<int, int> vmap;
  auto moved = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return p + shift; };
  for (int f : fa) {
    const int x = copy_corner(m, f, 0, vmap, moved), y = copy_corner(m, f, 1, vmap, moved),
              z = copy_corner(m, f, 2, vmap, moved);
    m.add_face(x, y, z, m.label[static_cast<size_t>(f)], copy);
  }
  r.counts["extra-parts"] += 1;
}

}  // namespace partsynth::sample

// Tested by tests/synth/remix_checks_test.cpp (each remix check on built shapes).
#include "partsynth/synth/remix/check_contacts.h"

#include <algorithm>
#include <limits>

#include "partsynth/synth/surface_gap.h"

namespace partsynth {

double part_gap(const PartLayout& L, int a, int b) {
  const size_t ia = static_cast<size_t>(a), ib = static_cast<size_t>(b);
  if (trees_intersect(L.trees[ia], L.trees[ib], L.mesh.V, L.mesh.F, L.mesh.V, L.mesh.F)) return 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  const double ab = surface_gap(L.mesh, L.part_vertices(a), L.part_faces[ib], origin, inf);
  const double ba = surface_gap(L.mesh, L.part_vertices(b), L.part_faces[ia], origin, inf);
  return std::min(ab, ba);
}

CheckResult check_contacts(const PartLayout& L, double max_gap) {
  CheckResult c = start_check("contacts", max_gap);
  const double diag = L.unit();
  for (const auto& [a, b] : L.adjacency) {
    const double g = part_gap(L, a, b) / diag;
    c.value = std::max(c.value, g);
    c.detail.push_back({a, b, g});
  }
  decide(c);
  return c;
}

}  // namespace partsynth

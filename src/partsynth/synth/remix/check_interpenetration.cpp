// Tested by tests/synth/remix_checks_test.cpp (each remix check on built shapes).
#include "partsynth/synth/remix/check_interpenetration.h"

namespace partsynth {

double intersection_length(const PartLayout& L, int a, int b) {
  double length = 0.0;
  for_each_intersecting_face_pair(
      L.trees[static_cast<size_t>(a)], L.trees[static_cast<size_t>(b)], L.mesh.V, L.mesh.F,
      L.mesh.V, L.mesh.F,
      [&](int, int, const TriTriResult& hit) { length += (hit.p1 - hit.p0).norm(); });
  return length;
}

CheckResult check_interpenetration(const PartLayout& L, double max_length) {
  CheckResult c = start_check("interpenetration", max_length);
  const double diag = L.unit();
  for (int a = 0; a < L.num_parts(); ++a)
    for (int b = a + 1; b < L.num_parts(); ++b) {
      if (L.adjacent(a, b)) continue;
      const double len = intersection_length(L, a, b) / diag;
      if (len > 0) c.detail.push_back({a, b, len});
      c.value += len;
    }
  decide(c);
  return c;
}

}  // namespace partsynth

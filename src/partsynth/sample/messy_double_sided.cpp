// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void add_double_sided_faces(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const int nf = m.num_faces();
  for (int f = 0; f < nf; ++f) {
    if (!rng.chance(in.double_sided_share)) continue;
    if (m.removed[static_cast<size_t>(m.component[static_cast<size_t>(f)])]) continue;
    const auto [a, b, c] = m.F[static_cast<size_t>(f)];
    m.add_face(a, c, b, m.label[static_cast<size_t>(f)], m.component[static_cast<size_t>(f)]);
    r.counts["double-sided"] += 1;
  }
}

}  // namespace partsynth::sample

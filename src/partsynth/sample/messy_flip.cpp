// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <utility>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void flip_windings(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const int nf = m.num_faces();
  for (int f = 0; f < nf; ++f)
    if (rng.chance(in.flip_face_share)) {
      std::swap(m.F[static_cast<size_t>(f)][1], m.F[static_cast<size_t>(f)][2]);
      r.counts["flipped-faces"] += 1;
    }
  const int ncomp = m.num_components();
  for (int c = 0; c < ncomp; ++c) {
    if (m.removed[static_cast<size_t>(c)] || !rng.chance(in.flip_component_probability)) continue;
    int n = 0;
    for (int f = 0; f < nf; ++f)
      if (m.component[static_cast<size_t>(f)] == c)
        std::swap(m.F[static_cast<size_t>(f)][1], m.F[static_cast<size_t>(f)][2]), ++n;
    if (n > 0) r.counts["flipped-components"] += 1;
  }
}

}  // namespace partsynth::sample

// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void add_fins(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  for (int i = 0; i < in.fins; ++i) {
    const int nf = m.num_faces();
    if (nf == 0) return;
    const int f = rng.integer(0, nf - 1);
    const int k = rng.integer(0, 2);
    if (m.removed[static_cast<size_t>(m.component[static_cast<size_t>(f)])]) continue;
    const Eigen::Vector3d n = m.normal(f);
    if (n.isZero()) continue;
    const int a = m.F[static_cast<size_t>(f)][static_cast<size_t>(k)],
              b = m.F[static_cast<size_t>(f)][static_cast<size_t>((k + 1) % 3)];
    const double len = (m.V[static_cast<size_t>(b)] - m.V[static_cast<size_t>(a)]).norm();
    const Eigen::Vector3d tip = 0.5 * (m.V[static_cast<size_t>(a)] + m.V[static_cast<size_t>(b)]) -
                                rng.uniform(0.3, 0.8) * len * n;
    const int p = m.add_vertex(tip);
    m.add_face(b, a, p, m.label[static_cast<size_t>(f)], m.component[static_cast<size_t>(f)]);
    r.counts["non-manifold"] += 1;
  }
}

}  // namespace partsynth::sample

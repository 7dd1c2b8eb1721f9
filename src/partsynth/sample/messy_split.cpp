// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void split_parts(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  const std::vector<std::vector<int>> by_component = faces_by_component(m);
  for (const int c : pick_components(m, rng, 24, in.split_probability)) {
    const std::vector<int>& faces = by_component[static_cast<size_t>(c)];
    const int pieces = rng.integer(2, std::max(2, in.split_pieces_max));
    // Longest axis of the face centroids' bounding box.
    Eigen::Vector3d lo = m.centroid(faces[0]), hi = lo;
    for (int f : faces) lo = lo.cwiseMin(m.centroid(f)), hi = hi.cwiseMax(m.centroid(f));
    Eigen::Index axis;
    (hi - lo).maxCoeff(&axis);
    const double span = hi[axis] - lo[axis];
    if (!(span > 0)) continue;
    std::vector<int> piece_component(static_cast<size_t>(pieces), -1);
    piece_component[0] = c;
    // Per piece > 0, the copy of each original vertex it uses.
    std::vector<std::map<int, int>> copies(static_cast<size_t>(pieces));
    int made = 0;
    for (int f : faces) {
      const double t = (m.centroid(f)[axis] - lo[axis]) / span;
      const int band = std::min(pieces - 1, static_cast<int>(std::floor(t * pieces)));
      if (band == 0) continue;
      if (piece_component[static_cast<size_t>(band)] < 0) {
        piece_component[static_cast<size_t>(band)] = m.add_component(
            m.component_names[static_cast<size_t>(c)] + "_piece" + std::to_string(band));
        ++made;
      }
      for (int k = 0; k < 3; ++k)
        m.F[static_cast<size_t>(f)][static_cast<size_t>(k)] = copy_corner(
            m, f, k, copies[static_cast<size_t>(band)], [](const Eigen::Vector3d& p) { return p; });
      m.component[static_cast<size_t>(f)] = piece_component[static_cast<size_t>(band)];
    }
    if (made > 0) {
      r.counts["split"] += 1;
      r.counts["split-pieces"] += made;
    }
  }
}

}  // namespace partsynth::sample

// Tested by tests/coanalysis/preparation/prepare_shape_test.cpp (one step of prepare_shape).
#include "partsynth/coanalysis/preparation/absorb_small_components.h"

#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include "partsynth/geometry/point_kd_tree.h"

namespace partsynth {

AbsorbResult absorb_small_components(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                     const Eigen::VectorXi& component, int count,
                                     double max_area_share) {
  const int nf = static_cast<int>(F.rows());
  std::vector<double> area(static_cast<size_t>(count), 0.0);
  double total = 0;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const double x = 0.5 * (b - a).cross(c - a).norm();
    area[static_cast<size_t>(component[f])] += x;
    total += x;
  }
  std::vector<int> host(static_cast<size_t>(count));
  for (int c = 0; c < count; ++c) host[static_cast<size_t>(c)] = c;
  std::vector<char> small(static_cast<size_t>(count), 0);
  int num_small = 0;
  for (int c = 0; c < count; ++c)
    if (area[static_cast<size_t>(c)] < max_area_share * total)
      small[static_cast<size_t>(c)] = 1, ++num_small;
  AbsorbResult out;
  if (num_small > 0 && num_small < count) {
    // Vertices of the large components, with their component.
    std::vector<char> seen(static_cast<size_t>(V.rows()), 0);
    std::vector<int> owner;
    std::vector<Eigen::Vector3d> pts;
    for (int f = 0; f < nf; ++f) {
      if (small[static_cast<size_t>(component[f])]) continue;
      for (int k = 0; k < 3; ++k) {
        const int v = F(f, k);
        if (seen[static_cast<size_t>(v)]) continue;
        seen[static_cast<size_t>(v)] = 1;
        pts.push_back(V.row(v));
        owner.push_back(component[f]);
      }
    }
    Eigen::MatrixXd P(static_cast<Eigen::Index>(pts.size()), 3);
    for (size_t i = 0; i < pts.size(); ++i) P.row(static_cast<Eigen::Index>(i)) = pts[i];
    const PointKdTree tree(P);
    std::vector<double> best(static_cast<size_t>(count), std::numeric_limits<double>::infinity());
    for (int f = 0; f < nf; ++f) {
      const int c = component[f];
      if (!small[static_cast<size_t>(c)]) continue;
      for (int k = 0; k < 3; ++k) {
        double d2 = 0;
        const Eigen::Vector3d q = V.row(F(f, k));
        const size_t idx = static_cast<size_t>(tree.nearest(q, &d2));
        if (d2 < best[static_cast<size_t>(c)])
          best[static_cast<size_t>(c)] = d2, host[static_cast<size_t>(c)] = owner[idx];
      }
    }
    out.absorbed = num_small;
  }
  // Renumber the hosts in order of first face.
  std::vector<int> id(static_cast<size_t>(count), -1);
  out.part.resize(nf);
  for (int f = 0; f < nf; ++f) {
    const int h = host[static_cast<size_t>(component[f])];
    if (id[static_cast<size_t>(h)] < 0) id[static_cast<size_t>(h)] = out.parts++;
    out.part[f] = id[static_cast<size_t>(h)];
  }
  return out;
}

}  // namespace partsynth

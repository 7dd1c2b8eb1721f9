// Tested by tests/graph/build_shape_graph_test.cpp (contacts of touching and gapped parts).
#include "partsynth/graph/contact_candidates.h"

namespace partsynth {

std::vector<int> faces_near_box(const Mesh& mesh, const std::vector<int>& faces, const Obb& box,
                                double margin) {
  std::vector<int> out;
  const Eigen::Vector3d h = box.half_extents.array() + margin;
  const Eigen::Matrix3d Rt = box.axes.transpose();
  for (int f : faces) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d l = Rt * (mesh.V.row(mesh.F(f, k)).transpose() - box.center);
      lo = lo.cwiseMin(l);
      hi = hi.cwiseMax(l);
    }
    if ((lo.array() <= h.array()).all() && (hi.array() >= -h.array()).all()) out.push_back(f);
  }
  return out;
}

ContactCandidates contact_candidates(const Mesh& mesh, const PartNode& a, const PartNode& b,
                                     double margin) {
  ContactCandidates c;
  c.faces_a = faces_near_box(mesh, a.faces, b.obb, margin);
  if (c.faces_a.empty()) return c;
  c.faces_b = faces_near_box(mesh, b.faces, a.obb, margin);
  if (c.faces_b.empty()) return c;
  c.tree_a = ObbTree::build(mesh.V, mesh.F, c.faces_a);
  c.tree_b = ObbTree::build(mesh.V, mesh.F, c.faces_b);
  return c;
}

}  // namespace partsynth

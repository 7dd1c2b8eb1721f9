#pragma once
// CGAL's SDF (CGAL::sdf_values, Surface_mesh_segmentation) on a partsynth Mesh: the peer of our
// Embree SDF in test_features (correlation) and bench/features_bench.cpp (speed). Include it in
// ONE translation unit per program: CGAL is slow to compile.
#include <cmath>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth::peer {

using CgalKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<CgalKernel::Point_3>;

/// `mesh` as a CGAL Surface_mesh; face_of[f] = CGAL face index of our face f, or -1 when CGAL's
/// halfedge structure refused it (non-manifold or degenerate).
inline CgalMesh to_cgal(const Mesh& mesh, std::vector<int>& face_of) {
  CgalMesh sm;
  std::vector<CgalMesh::Vertex_index> v;
  for (int i = 0; i < mesh.num_vertices(); ++i)
    v.push_back(sm.add_vertex(CgalKernel::Point_3(mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2))));
  face_of.assign(static_cast<size_t>(mesh.num_faces()), -1);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto a = v[mesh.F(f, 0)], b = v[mesh.F(f, 1)], c = v[mesh.F(f, 2)];
    if (a == b || b == c || a == c) continue;
    const auto fi = sm.add_face(a, b, c);
    if (fi != CgalMesh::null_face()) face_of[f] = static_cast<int>(fi.idx());
  }
  return sm;
}

/// CGAL's raw SDF values (postprocess = false: no smoothing, no normalization) with the given
/// rays and full cone angle, per CGAL face index.
inline std::vector<double> cgal_sdf(CgalMesh& sm, int rays, double cone_degrees,
                                    bool postprocess = false) {
  auto map = sm.add_property_map<CgalMesh::Face_index, double>("f:sdf_peer", 0.0).first;
  CGAL::sdf_values(sm, map, cone_degrees * CGAL_PI / 180.0, static_cast<std::size_t>(rays),
                   postprocess);
  std::vector<double> out;
  for (auto f : sm.faces()) out.push_back(map[f]);
  sm.remove_property_map(map);
  return out;
}

/// Pearson correlation of ours[f] with theirs[face_of[f]] over the faces both have. CGAL's raw
/// values are −1 where no ray was accepted (its postprocess fills them from neighbours): with
/// skip_missing those faces are left out.
inline double sdf_correlation(const Eigen::VectorXd& ours, const std::vector<double>& theirs,
                              const std::vector<int>& face_of, bool skip_missing = true) {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (size_t f = 0; f < face_of.size(); ++f) {
    if (face_of[f] < 0 || (skip_missing && theirs[static_cast<size_t>(face_of[f])] < 0)) continue;
    const double x = ours[static_cast<Eigen::Index>(f)],
                 y = theirs[static_cast<size_t>(face_of[f])];
    n += 1, sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
  }
  const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
  return vx > 0 && vy > 0 ? cov / std::sqrt(vx * vy) : 0.0;
}

}  // namespace partsynth::peer

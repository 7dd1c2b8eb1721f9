// Tested by tests/explore/part_edits_test.cpp (contacts of copied parts).
#include "partsynth/explore/contact_from_obbs.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "partsynth/graph/contact_frame.h"

namespace partsynth {
namespace {

void crossings_of_edges_with_faces(const Obb& a, const Obb& b, double tol,
                                   std::vector<Eigen::Vector3d>& out) {
  const std::array<Eigen::Vector3d, 8> c = a.corners();
  // Edges join corners differing in one bit.
  for (int i = 0; i < 8; ++i)
    for (int bit = 0; bit < 3; ++bit) {
      const int j = i | (1 << bit);
      if (j == i) continue;
      const Eigen::Vector3d p0 = b.to_local(c[static_cast<size_t>(i)]);
      const Eigen::Vector3d p1 = b.to_local(c[static_cast<size_t>(j)]);
      for (int axis = 0; axis < 3; ++axis)
        for (int side = -1; side <= 1; side += 2) {
          const double plane = side * b.half_extents[axis];
          const double d0 = p0[axis] - plane, d1 = p1[axis] - plane;
          if ((d0 > 0 && d1 > 0) || (d0 < 0 && d1 < 0) || d0 == d1) continue;
          const double t = d0 / (d0 - d1);
          const Eigen::Vector3d x = p0 + t * (p1 - p0);
          bool inside = true;
          for (int k = 0; k < 3; ++k)
            if (k != axis && std::abs(x[k]) > b.half_extents[k] + tol) inside = false;
          if (inside) out.push_back(b.to_world(x));
        }
    }
}

}  // namespace

std::vector<Eigen::Vector3d> obb_edge_face_crossings(const Obb& a, const Obb& b, double tolerance) {
  const double scale = std::max(std::min(a.diameter(), b.diameter()), 1e-300);
  const double tol = tolerance * scale;
  std::vector<Eigen::Vector3d> raw;
  crossings_of_edges_with_faces(a, b, tol, raw);
  crossings_of_edges_with_faces(b, a, tol, raw);
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3d& x : raw) {
    bool dup = false;
    for (const Eigen::Vector3d& y : out)
      if ((x - y).norm() <= tol) dup = true;
    if (!dup) out.push_back(x);
  }
  return out;
}

bool contact_from_obbs(const Obb& obb_p, const Obb& obb_q, Contact& out, int* num_points) {
  const std::vector<Eigen::Vector3d> pts = obb_edge_face_crossings(obb_p, obb_q);
  if (num_points) *num_points = static_cast<int>(pts.size());
  if (pts.size() < 3) return false;
  out = contact_from_points(pts, obb_p.center - obb_q.center);
  return true;
}

}  // namespace partsynth

#pragma once
// Tiny meshes built in code for exact-expectation tests.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "partsynth/core/shape.h"

namespace partsynth::testing {

/// Closed, outward-oriented box: 8 vertices, 12 triangles. Corner k has local coordinate
/// s_i·half[i], s_i = +1 when bit i of k is set (as Obb::corners()).
inline Mesh box_mesh(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                     const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  Mesh m;
  m.V.resize(8, 3);
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d l((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                      (k & 4) ? half.z() : -half.z());
    m.V.row(k) = (center + R * l).transpose();
  }
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 1, 2, 3,  // -z
      4, 5, 6, 5, 7, 6,     // +z
      0, 1, 4, 1, 5, 4,     // -y
      2, 6, 3, 3, 6, 7,     // +y
      0, 4, 2, 2, 4, 6,     // -x
      1, 3, 5, 3, 7, 5;     // +x
  return m;
}

/// Append `part` to `shape` as a new component with label `label`.
inline void append_part(Shape& shape, const Mesh& part, int label) {
  const int nv = shape.mesh.num_vertices(), nf = shape.mesh.num_faces();
  const int comp = shape.components.size() ? shape.components.maxCoeff() + 1 : 0;
  shape.mesh.V.conservativeResize(nv + part.num_vertices(), 3);
  shape.mesh.V.bottomRows(part.num_vertices()) = part.V;
  shape.mesh.F.conservativeResize(nf + part.num_faces(), 3);
  shape.mesh.F.bottomRows(part.num_faces()) = part.F.array() + nv;
  shape.labels.conservativeResize(nf + part.num_faces());
  shape.labels.tail(part.num_faces()).setConstant(label);
  shape.components.conservativeResize(nf + part.num_faces());
  shape.components.tail(part.num_faces()).setConstant(comp);
}

inline Eigen::Matrix3d rotation_z(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace partsynth::testing

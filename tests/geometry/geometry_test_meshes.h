#pragma once
// Tiny meshes built in code for the geometry tests.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "partsynth/core/mesh.h"

namespace partsynth::testing {

/// UV sphere: north pole, stacks−1 rings of `slices` vertices (ring vertex j at azimuth
/// 2πj/slices, so (r,0,0)+center is a vertex when stacks is even), south pole.
/// 2·slices·(stacks−1) faces, counter-clockwise seen from outside.
inline Mesh uv_sphere(double r, int slices, int stacks,
                      const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  Mesh m;
  const int rings = stacks - 1;
  m.V.resize(2 + rings * slices, 3);
  m.V.row(0) = (center + Eigen::Vector3d(0, 0, r)).transpose();
  for (int i = 0; i < rings; ++i) {
    const double th = M_PI * (i + 1) / stacks;
    for (int j = 0; j < slices; ++j) {
      const double ph = 2.0 * M_PI * j / slices;
      m.V.row(1 + i * slices + j) =
          (center + r * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                                        std::cos(th)))
              .transpose();
    }
  }
  const int south = 1 + rings * slices;
  m.V.row(south) = (center + Eigen::Vector3d(0, 0, -r)).transpose();
  m.F.resize(2 * slices * rings, 3);
  int f = 0;
  auto ring = [&](int i, int j) { return 1 + i * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) m.F.row(f++) << 0, ring(0, j), ring(0, j + 1);
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < slices; ++j) {
      m.F.row(f++) << ring(i, j), ring(i + 1, j), ring(i + 1, j + 1);
      m.F.row(f++) << ring(i, j), ring(i + 1, j + 1), ring(i, j + 1);
    }
  for (int j = 0; j < slices; ++j)
    m.F.row(f++) << ring(rings - 1, j), south, ring(rings - 1, j + 1);
  return m;
}

/// The 8 corners of the box center + R·diag(h)·s, s ∈ {±1}³, as an 8 by 3 matrix
/// (row k has s_i = +1 when bit i of k is set).
inline Eigen::MatrixXd box_corners(const Eigen::Vector3d& center, const Eigen::Matrix3d& R,
                                   const Eigen::Vector3d& h) {
  Eigen::MatrixXd P(8, 3);
  for (int k = 0; k < 8; ++k) {
    Eigen::Vector3d l;
    for (int i = 0; i < 3; ++i) l[i] = ((k >> i) & 1) ? h[i] : -h[i];
    P.row(k) = (center + R * l).transpose();
  }
  return P;
}

/// A fixed generic rotation (no axis-aligned columns).
inline Eigen::Matrix3d generic_rotation() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace partsynth::testing

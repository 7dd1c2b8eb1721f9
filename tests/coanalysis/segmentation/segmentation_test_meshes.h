#pragma once
// Tiny meshes for the segmentation tests, built in code.
#include <cmath>

#include <Eigen/Core>

#include "partsynth/core/shape.h"
#include "test_meshes.h"

namespace partsynth::testing {

/// Two triangles sharing the edge a=(0,0,0)–b=(0,1,0), the second folded by `beta` out of the
/// plane of the first: beta > 0 lifts its far corner above the first face (a valley, concave),
/// beta < 0 lowers it (a ridge, convex). Consistently oriented.
inline Mesh folded_pair(double beta) {
  Mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 0, 1, 0, 1, 0, 0, -std::cos(beta), 0, std::sin(beta);
  m.F.resize(2, 3);
  m.F << 0, 2, 1,  // normal +z
      0, 1, 3;
  return m;
}

/// An open sheet of 2·nx·ny·2 triangles: a floor (x in [0,1], z = 0, normal +z) and a wall
/// (x = 1, z in [0,1], normal −x) meeting in a concave crease at x = 1. Faces with index
/// < 2·nx·ny are the floor.
inline Shape folded_sheet(int nx, int ny) {
  Shape s;
  s.name = "sheet";
  const int nu = 2 * nx;
  s.mesh.V.resize((nu + 1) * (ny + 1), 3);
  for (int i = 0; i <= nu; ++i)
    for (int j = 0; j <= ny; ++j) {
      const double u = 2.0 * i / nu, v = double(j) / ny;
      s.mesh.V.row(i * (ny + 1) + j) =
          u <= 1 ? Eigen::RowVector3d(u, v, 0) : Eigen::RowVector3d(1, v, u - 1);
    }
  s.mesh.F.resize(2 * nu * ny, 3);
  int f = 0;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < ny; ++j) {
      const int a = i * (ny + 1) + j, b = (i + 1) * (ny + 1) + j, c = b + 1, d = a + 1;
      s.mesh.F.row(f++) << a, b, c;
      s.mesh.F.row(f++) << a, c, d;
    }
  s.labels = Eigen::VectorXi::Constant(f, -1);
  s.components = Eigen::VectorXi::Zero(f);
  return s;
}

/// A shape made of the given meshes, one component each, labels = component.
inline Shape shape_of(const std::vector<Mesh>& parts) {
  Shape s;
  s.name = "parts";
  s.mesh.V.resize(0, 3);
  s.mesh.F.resize(0, 3);
  for (size_t i = 0; i < parts.size(); ++i) append_part(s, parts[i], static_cast<int>(i));
  return s;
}

}  // namespace partsynth::testing

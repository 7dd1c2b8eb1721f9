#pragma once
// Meshes built in code for the feature tests: spheres, cylinders, robustness cases.
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/mesh.h"
#include "test_meshes.h"

namespace partsynth::testing {

/// Icosphere of radius r: subdivisions s (20·4^s faces), outward oriented.
inline Mesh icosphere(int s, double r = 1.0, const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  Eigen::MatrixXd V(12, 3);
  V << -1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, 0, 0, -1, t, 0, 1, t, 0, -1, -t, 0, 1, -t, t, 0, -1, t,
      0, 1, -t, 0, -1, -t, 0, 1;
  Eigen::MatrixXi F(20, 3);
  F << 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7,
      1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8,
      1;
  for (int it = 0; it < s; ++it) {
    std::vector<Eigen::RowVector3d> verts;
    for (int i = 0; i < V.rows(); ++i) verts.push_back(V.row(i));
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto itm = mid.find(key);
      if (itm != mid.end()) return itm->second;
      verts.push_back(0.5 * (verts[a] + verts[b]));
      return mid[key] = static_cast<int>(verts.size()) - 1;
    };
    Eigen::MatrixXi G(F.rows() * 4, 3);
    for (int f = 0; f < F.rows(); ++f) {
      const int a = F(f, 0), b = F(f, 1), c2 = F(f, 2);
      const int ab = midpoint(a, b), bc = midpoint(b, c2), ca = midpoint(c2, a);
      G.row(4 * f) << a, ab, ca;
      G.row(4 * f + 1) << b, bc, ab;
      G.row(4 * f + 2) << c2, ca, bc;
      G.row(4 * f + 3) << ab, bc, ca;
    }
    V.resize(static_cast<Eigen::Index>(verts.size()), 3);
    for (size_t i = 0; i < verts.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = verts[i];
    F = G;
  }
  for (int i = 0; i < V.rows(); ++i) V.row(i) = c.transpose() + r * V.row(i).normalized();
  return {V, F};
}

/// Closed cylinder along y: radius r, from y=0 to y=h, n around, m rings, caps fanned to centers.
inline Mesh cylinder(double r, double h, int n, int m) {
  Eigen::MatrixXd V((m + 1) * n + 2, 3);
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * std::numbers::pi * i / n;
      V.row(j * n + i) << r * std::cos(a), h * j / m, -r * std::sin(a);
    }
  const int bottom = (m + 1) * n, top = bottom + 1;
  V.row(bottom) << 0, 0, 0;
  V.row(top) << 0, h, 0;
  std::vector<Eigen::RowVector3i> f;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = a + n, d = b + n;
      f.emplace_back(a, b, d);
      f.emplace_back(a, d, c);
    }
  for (int i = 0; i < n; ++i) {
    f.emplace_back(bottom, (i + 1) % n, i);
    f.emplace_back(top, m * n + i, m * n + (i + 1) % n);
  }
  Eigen::MatrixXi F(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i) F.row(static_cast<Eigen::Index>(i)) = f[i];
  return {V, F};
}

/// Regular tetrahedron, outward.
inline Mesh tetrahedron() {
  Eigen::MatrixXd V(4, 3);
  V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  Eigen::MatrixXi F(4, 3);
  F << 0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2;
  return {V, F};
}

/// Open n×n grid in the xz plane (facing +y), unit size.
inline Mesh grid(int n) {
  Eigen::MatrixXd V((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) V.row(j * (n + 1) + i) << double(i) / n, 0, double(j) / n;
  Eigen::MatrixXi F(2 * n * n, 3);
  int k = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      F.row(k++) << a, c, b;
      F.row(k++) << b, c, d;
    }
  return {V, F};
}

/// Concatenate meshes (separate components).
inline Mesh concat(const Mesh& a, const Mesh& b) {
  Mesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

}  // namespace partsynth::testing

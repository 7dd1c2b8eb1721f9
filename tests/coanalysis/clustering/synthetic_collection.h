#pragma once
// Small collections built in code for the clustering and refinement tests: flat grid meshes
// with hand-made features and segmentations.
#include <random>
#include <string>
#include <vector>

#include "partsynth/coanalysis/features/face_features.h"
#include "partsynth/core/shape.h"

namespace partsynth::testing {

/// An nx × ny grid of unit squares in the z = 0 plane, two triangles per square (2·nx·ny faces;
/// face 2·(y·nx + x) and +1 cover square (x, y)).
inline Shape grid_shape(const std::string& name, int nx, int ny) {
  Shape s;
  s.name = name;
  s.mesh.V.resize((nx + 1) * (ny + 1), 3);
  for (int y = 0; y <= ny; ++y)
    for (int x = 0; x <= nx; ++x) s.mesh.V.row(y * (nx + 1) + x) << x, y, 0;
  s.mesh.F.resize(2 * nx * ny, 3);
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const int v = y * (nx + 1) + x, f = 2 * (y * nx + x);
      s.mesh.F.row(f) << v, v + 1, v + nx + 2;
      s.mesh.F.row(f + 1) << v, v + nx + 2, v + nx + 1;
    }
  s.labels = Eigen::VectorXi::Constant(s.mesh.F.rows(), -1);
  s.components = Eigen::VectorXi::Zero(s.mesh.F.rows());
  return s;
}

/// Which half of a grid face lies in: 0 for x < nx/2, 1 otherwise.
inline int grid_half(int face, int nx) { return ((face / 2) % nx) < nx / 2 ? 0 : 1; }

/// Features of a grid shape: "a" ≈ half (0 or 1) plus noise, "b" uniform noise (uninformative),
/// "sc" categorical with 3 categories, = half (category 2 never used).
inline FaceFeatures grid_features(const Shape& s, int nx, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.08);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  FaceFeatures f;
  f.names = {"a", "b", "sc"};
  f.categories = {0, 0, 3};
  f.values.resize(s.num_faces(), 3);
  for (int i = 0; i < s.num_faces(); ++i) {
    const int h = grid_half(i, nx);
    f.values.row(i) << h + noise(rng), uni(rng), h;
  }
  return f;
}

/// n grid shapes, each segmented into its two halves further cut in rows (4 segments: ids
/// 0,1 left, 2,3 right), with features from grid_features.
struct SyntheticCollection {
  std::vector<Shape> shapes;
  std::vector<FaceFeatures> features;
  std::vector<std::vector<int>> segments;
  std::vector<std::vector<int>> truth;  ///< the half of every face
};

inline SyntheticCollection synthetic_collection(int n, int nx = 8, int ny = 6) {
  SyntheticCollection c;
  for (int s = 0; s < n; ++s) {
    std::string name = "g";  // (not "g" + to_string: GCC 12 -O3 reports a false -Wrestrict)
    name.append(std::to_string(s));
    c.shapes.push_back(grid_shape(name, nx, ny));
    c.features.push_back(grid_features(c.shapes.back(), nx, 17u + static_cast<unsigned>(s)));
    std::vector<int> seg, tr;
    for (int f = 0; f < c.shapes.back().num_faces(); ++f) {
      const int h = grid_half(f, nx), row = (f / 2) / nx;
      seg.push_back(2 * h + (row < ny / 2 ? 0 : 1));
      tr.push_back(h);
    }
    c.segments.push_back(seg);
    c.truth.push_back(tr);
  }
  return c;
}

}  // namespace partsynth::testing

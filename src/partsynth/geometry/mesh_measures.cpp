#include "partsynth/geometry/mesh_measures.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "partsynth/core/mesh_shape.h"

namespace partsynth {
namespace {

void check_faces(const Eigen::MatrixXi& F, const char* where) { require_faces_shape(where, F); }

void check_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const char* where) {
  require_mesh_shape(where, V, F);
}

Eigen::Vector3d corner(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, Eigen::Index f, int k) {
  return V.row(F(f, k)).transpose();
}

}  // namespace

Eigen::VectorXd face_areas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  check_mesh(V, F, "face_areas");
  Eigen::VectorXd A(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = corner(V, F, f, 0);
    A[f] = 0.5 * (corner(V, F, f, 1) - a).cross(corner(V, F, f, 2) - a).norm();
  }
  return A;
}

Eigen::MatrixXd face_normals(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  check_mesh(V, F, "face_normals");
  Eigen::MatrixXd N(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = corner(V, F, f, 0);
    const Eigen::Vector3d n = (corner(V, F, f, 1) - a).cross(corner(V, F, f, 2) - a);
    const double len = n.norm();
    if (len > 0.0)
      N.row(f) = (n / len).transpose();
    else
      N.row(f).setZero();
  }
  return N;
}

Eigen::MatrixXd face_centroids(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  check_mesh(V, F, "face_centroids");
  Eigen::MatrixXd C(F.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    C.row(f) = (V.row(F(f, 0)) + V.row(F(f, 1)) + V.row(F(f, 2))) / 3.0;
  return C;
}

double bounding_box_diagonal(const Eigen::MatrixXd& V) {
  require_vertices_shape("bounding_box_diagonal", V);
  if (V.rows() == 0) return 0.0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

FaceComponents face_components(const Eigen::MatrixXi& F) {
  check_faces(F, "face_components");
  const int nv = F.size() > 0 ? F.maxCoeff() + 1 : 0;
  std::vector<int> parent(static_cast<size_t>(nv));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x) {
      int& px = parent[static_cast<size_t>(x)];
      px = parent[static_cast<size_t>(px)];  // path halving
      x = px;
    }
    return x;
  };
  auto unite = [&](int x, int y) {
    x = find(x);
    y = find(y);
    if (x != y) parent[static_cast<size_t>(std::max(x, y))] = std::min(x, y);
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    unite(F(f, 0), F(f, 1));
    unite(F(f, 0), F(f, 2));
  }
  FaceComponents out;
  out.component.resize(F.rows());
  std::vector<int> id(static_cast<size_t>(nv), -1);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    int& c = id[static_cast<size_t>(find(F(f, 0)))];
    if (c < 0) c = out.count++;
    out.component[f] = c;
  }
  return out;
}

Eigen::MatrixXi face_adjacency(const Eigen::MatrixXi& F) {
  check_faces(F, "face_adjacency");
  struct HalfEdge {
    int lo, hi, face, slot;
  };
  std::vector<HalfEdge> edges;
  edges.reserve(static_cast<size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = F(f, k), v = F(f, (k + 1) % 3);
      if (u == v) continue;  // degenerate edge
      edges.push_back({std::min(u, v), std::max(u, v), static_cast<int>(f), k});
    }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& a, const HalfEdge& b) {
    if (a.lo != b.lo) return a.lo < b.lo;
    if (a.hi != b.hi) return a.hi < b.hi;
    if (a.face != b.face) return a.face < b.face;
    return a.slot < b.slot;
  });
  Eigen::MatrixXi A = Eigen::MatrixXi::Constant(F.rows(), 3, -1);
  for (size_t g = 0; g < edges.size();) {
    size_t e = g + 1;
    while (e < edges.size() && edges[e].lo == edges[g].lo && edges[e].hi == edges[g].hi) ++e;
    const size_t k = e - g;
    if (k >= 2) {
      for (size_t i = g; i < e; ++i) {
        const HalfEdge& next = edges[g + (i - g + 1) % k];
        if (next.face != edges[i].face) A(edges[i].face, edges[i].slot) = next.face;
      }
    }
    g = e;
  }
  return A;
}

}  // namespace partsynth

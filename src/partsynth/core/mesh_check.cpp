#include "partsynth/core/mesh_check.h"

#include <algorithm>
#include <array>
#include <unordered_set>

#include <Eigen/Geometry>

#include "partsynth/core/log.h"

namespace partsynth {
namespace {
struct TriKeyHash {
  size_t operator()(const std::array<int, 3>& k) const {
    size_t h = static_cast<size_t>(k[0]) * 73856093u;
    h ^= static_cast<size_t>(k[1]) * 19349663u;
    h ^= static_cast<size_t>(k[2]) * 83492791u;
    return h;
  }
};
}  // namespace

MeshCheck check_mesh(const Mesh& mesh, double rel_area_eps) {
  MeshCheck out;
  const int nf = mesh.num_faces();
  out.usable = Eigen::VectorXi::Ones(nf);
  if (nf == 0) return out;
  double diag2 = 0.0;
  if (mesh.num_vertices() > 0)
    diag2 = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).squaredNorm();
  const double area_eps = rel_area_eps * std::max(diag2, 1e-300);
  std::unordered_set<std::array<int, 3>, TriKeyHash> seen;
  seen.reserve(static_cast<size_t>(nf) * 2);
  for (int f = 0; f < nf; ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    bool degenerate = a == b || b == c || a == c;
    if (!degenerate) {
      Eigen::Vector3d e1 = mesh.V.row(b) - mesh.V.row(a);
      Eigen::Vector3d e2 = mesh.V.row(c) - mesh.V.row(a);
      degenerate = 0.5 * e1.cross(e2).norm() <= area_eps;
    }
    if (degenerate) {
      out.degenerate_faces.push_back(f);
      out.usable[f] = 0;
      continue;
    }
    std::array<int, 3> key{a, b, c};
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) {
      out.duplicate_faces.push_back(f);
      out.usable[f] = 0;
    }
  }
  return out;
}

void warn_mesh_check(const std::string& file, const MeshCheck& check) {
  if (!check.degenerate_faces.empty())
    warn(file + ": " + std::to_string(check.degenerate_faces.size()) +
         " degenerate (zero-area) face(s) (first: face " +
         std::to_string(check.degenerate_faces.front()) + "); excluded from computations");
  if (!check.duplicate_faces.empty())
    warn(file + ": " + std::to_string(check.duplicate_faces.size()) +
         " duplicate face(s) (first: face " + std::to_string(check.duplicate_faces.front()) +
         "); excluded from computations");
}

}  // namespace partsynth

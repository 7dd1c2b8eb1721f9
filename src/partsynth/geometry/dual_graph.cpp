#include "partsynth/geometry/dual_graph.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>

#include <Eigen/Geometry>

#include "partsynth/core/mesh_shape.h"

namespace partsynth {
namespace {

struct HalfEdge {
  int a, b;  // undirected key, a < b
  int face;
  int slot;      // edge (F(f,slot), F(f,slot+1))
  bool forward;  // F(f,slot) == a
};

}  // namespace

DualGraph dual_graph(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  require_mesh_shape("dual_graph", V, F);

  const int nf = static_cast<int>(F.rows());
  DualGraph g;
  g.num_faces = nf;
  g.incident.assign(nf, {});

  // Unit normals (zero for degenerate faces).
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(nf, 3);
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
    const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    const double len = n.norm();
    const double scale =
        std::max({(p1 - p0).squaredNorm(), (p2 - p0).squaredNorm(), (p2 - p1).squaredNorm()});
    if (len > 1e-14 * scale && std::isfinite(len)) N.row(f) = n / len;
  }

  std::vector<HalfEdge> he;
  he.reserve(static_cast<size_t>(nf) * 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a == b) continue;
      he.push_back({std::min(a, b), std::max(a, b), f, k, a < b});
    }
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    if (x.a != y.a) return x.a < y.a;
    if (x.b != y.b) return x.b < y.b;
    if (x.face != y.face) return x.face < y.face;
    return x.slot < y.slot;
  });

  auto make_edge = [&](const HalfEdge& h0, const HalfEdge& h1) {
    DualEdge e;
    e.f0 = h0.face;
    e.f1 = h1.face;
    e.v0 = h0.a;
    e.v1 = h0.b;
    const Eigen::Vector3d pa = V.row(h0.a), pb = V.row(h0.b);
    e.length = (pb - pa).norm();
    Eigen::Vector3d n0 = N.row(h0.face).transpose(), n1 = N.row(h1.face).transpose();
    // Consistent orientation traverses the shared edge in opposite directions.
    if (h0.forward == h1.forward) n1 = -n1;
    if (n0.squaredNorm() == 0 || n1.squaredNorm() == 0) return e;
    const double c = std::clamp(n0.dot(n1), -1.0, 1.0);
    const double s = n0.cross(n1).norm();
    const double angle = std::atan2(s, c);
    if (!(angle > 1e-9)) return e;
    e.angle = angle;
    // Opposite corners: the vertex of each face not on the shared edge.
    auto opposite = [&](int f) {
      for (int k = 0; k < 3; ++k)
        if (F(f, k) != h0.a && F(f, k) != h0.b) return Eigen::Vector3d(V.row(F(f, k)));
      return Eigen::Vector3d(pa);
    };
    const Eigen::Vector3d mid = 0.5 * (pa + pb);
    const Eigen::Vector3d q0 = opposite(h0.face), q1 = opposite(h1.face);
    // Height of each opposite corner above the other face's plane, normalized by distance.
    const double d1 = n0.dot(q1 - mid) / std::max((q1 - mid).norm(), 1e-300);
    const double d0 = n1.dot(q0 - mid) / std::max((q0 - mid).norm(), 1e-300);
    e.concave = d0 + d1 > 0;
    return e;
  };

  for (size_t i = 0; i < he.size();) {
    size_t j = i;
    while (j < he.size() && he[j].a == he[i].a && he[j].b == he[i].b) ++j;
    // A face listing the same edge twice (degenerate) counts once: skip its repeats.
    for (size_t p = i; p < j; ++p) {
      if (p > i && he[p].face == he[p - 1].face) continue;
      for (size_t q = p + 1; q < j; ++q)
        if (he[q].face != he[q - 1].face && he[q].face != he[p].face)
          g.edges.push_back(make_edge(he[p], he[q]));
    }
    i = j;
  }
  std::sort(g.edges.begin(), g.edges.end(), [](const DualEdge& x, const DualEdge& y) {
    return std::tie(x.f0, x.f1, x.v0, x.v1) < std::tie(y.f0, y.f1, y.v0, y.v1);
  });
  for (int e = 0; e < static_cast<int>(g.edges.size()); ++e) {
    g.incident[g.edges[e].f0].push_back(e);
    g.incident[g.edges[e].f1].push_back(e);
  }
  return g;
}

Eigen::VectorXi dual_components(const DualGraph& graph, int* count) {
  Eigen::VectorXi comp = Eigen::VectorXi::Constant(graph.num_faces, -1);
  int c = 0;
  std::vector<int> stack;
  for (int s = 0; s < graph.num_faces; ++s) {
    if (comp[s] >= 0) continue;
    comp[s] = c;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int e : graph.incident[f]) {
        const int o = graph.edges[e].f0 == f ? graph.edges[e].f1 : graph.edges[e].f0;
        if (comp[o] < 0) {
          comp[o] = c;
          stack.push_back(o);
        }
      }
    }
    ++c;
  }
  if (count) *count = c;
  return comp;
}

}  // namespace partsynth

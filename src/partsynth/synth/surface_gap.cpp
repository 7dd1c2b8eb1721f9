#include "partsynth/synth/surface_gap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "partsynth/geometry/point_triangle_distance.h"

namespace partsynth {
namespace {

struct Node {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  int left = -1, right = -1;  ///< children, or −1 for a leaf
  int begin = 0, end = 0;     ///< leaf faces [begin, end) of the order array
};

class FaceTree {
 public:
  FaceTree(const Mesh& m, std::vector<int> faces) : m_(m), order_(std::move(faces)) {
    mid_.resize(order_.size());
    for (size_t i = 0; i < order_.size(); ++i) mid_[i] = centroid(order_[i]);
    idx_.resize(order_.size());
    for (size_t i = 0; i < idx_.size(); ++i) idx_[i] = static_cast<int>(i);
    if (!order_.empty()) build(0, static_cast<int>(order_.size()));
  }

  /// Lower the squared distance `best` to the closest face to p, if closer.
  void closest(const Eigen::Vector3d& p, double& best) const {
    if (nodes_.empty()) return;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[static_cast<size_t>(stack[--top])];
      if (box_distance2(n, p) >= best) continue;
      if (n.left < 0) {
        for (int i = n.begin; i < n.end; ++i) {
          const int f = order_[static_cast<size_t>(idx_[static_cast<size_t>(i)])];
          best = std::min(best, point_triangle_squared_distance(p, m_.V.row(m_.F(f, 0)).transpose(),
                                                                m_.V.row(m_.F(f, 1)).transpose(),
                                                                m_.V.row(m_.F(f, 2)).transpose()));
        }
        continue;
      }
      const double dl = box_distance2(nodes_[static_cast<size_t>(n.left)], p);
      const double dr = box_distance2(nodes_[static_cast<size_t>(n.right)], p);
      if (top + 2 > 128) continue;  // cannot happen for balanced trees of < 2^60 faces
      if (dl < dr) {
        stack[top++] = n.right;
        stack[top++] = n.left;
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
  }

 private:
  Eigen::Vector3d centroid(int f) const {
    return (m_.V.row(m_.F(f, 0)) + m_.V.row(m_.F(f, 1)) + m_.V.row(m_.F(f, 2))).transpose() / 3.0;
  }
  static double box_distance2(const Node& n, const Eigen::Vector3d& p) {
    const Eigen::Vector3d d = (n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0);
    return d.squaredNorm();
  }
  int build(int begin, int end) {
    const int id = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Node n;
    n.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    n.hi = -n.lo;
    Eigen::Vector3d clo = n.lo, chi = n.hi;
    for (int i = begin; i < end; ++i) {
      const int f = order_[static_cast<size_t>(idx_[static_cast<size_t>(i)])];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d v = m_.V.row(m_.F(f, k)).transpose();
        n.lo = n.lo.cwiseMin(v);
        n.hi = n.hi.cwiseMax(v);
      }
      clo = clo.cwiseMin(mid_[static_cast<size_t>(idx_[static_cast<size_t>(i)])]);
      chi = chi.cwiseMax(mid_[static_cast<size_t>(idx_[static_cast<size_t>(i)])]);
    }
    n.begin = begin;
    n.end = end;
    if (end - begin > 4) {
      int axis;
      (chi - clo).maxCoeff(&axis);
      const int half = (begin + end) / 2;
      std::nth_element(
          idx_.begin() + begin, idx_.begin() + half, idx_.begin() + end, [&](int a, int b) {
            return mid_[static_cast<size_t>(a)][axis] < mid_[static_cast<size_t>(b)][axis];
          });
      n.left = build(begin, half);
      n.right = build(half, end);
    }
    nodes_[static_cast<size_t>(id)] = n;
    return id;
  }

  const Mesh& m_;
  std::vector<int> order_;
  std::vector<Eigen::Vector3d> mid_;
  std::vector<int> idx_;
  std::vector<Node> nodes_;
};

}  // namespace

double surface_gap(const Mesh& m, const std::vector<int>& vertices, const std::vector<int>& faces,
                   const Eigen::Vector3d& c, double radius) {
  std::vector<int> near_vertices;
  double nearest_vertex = std::numeric_limits<double>::infinity();
  for (int v : vertices) {
    const double d = (m.V.row(v).transpose() - c).norm();
    nearest_vertex = std::min(nearest_vertex, d);
    if (d <= radius) near_vertices.push_back(v);
  }
  std::vector<int> near_faces;
  for (int f : faces) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), d = m.V.row(m.F(f, 2));
    const Eigen::Vector3d mid = (a + b + d) / 3.0;
    const double r = std::max({(a - mid).norm(), (b - mid).norm(), (d - mid).norm()});
    if ((mid - c).norm() - r <= 2.0 * radius) near_faces.push_back(f);
  }
  if (near_vertices.empty() || near_faces.empty()) return nearest_vertex;
  const FaceTree tree(m, std::move(near_faces));
  // Vertices closest to the center first: they are likely to give a small bound early.
  std::sort(near_vertices.begin(), near_vertices.end(), [&](int a, int b) {
    return (m.V.row(a).transpose() - c).squaredNorm() < (m.V.row(b).transpose() - c).squaredNorm();
  });
  double best = std::numeric_limits<double>::infinity();
  for (int v : near_vertices) {
    tree.closest(m.V.row(v).transpose(), best);
    if (best == 0.0) break;
  }
  return std::sqrt(best);
}

}  // namespace partsynth

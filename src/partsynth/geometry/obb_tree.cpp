#include "partsynth/geometry/obb_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "partsynth/core/error.h"
#include "partsynth/core/mesh_shape.h"
#include "partsynth/geometry/obb_overlap.h"
#include "partsynth/geometry/pca.h"
#include "partsynth/geometry/point_triangle_distance.h"

namespace partsynth {
namespace {

/// A face during the build: centroid, local (compacted) vertex ids, input face id.
struct Item {
  Eigen::Vector3d c;
  int v[3];
  int face;
};

/// Nodes with more faces than this get the iterative (accurate) eigen-solver, smaller ones the
/// closed form (3× faster; any orthonormal frame bounds correctly). Keeps the root and upper
/// levels equal to obb_from_faces while the ~2n small nodes stay cheap.
constexpr std::ptrdiff_t k_accurate_min_faces = 64;

/// PCA OBB of the distinct vertices of items [begin, end) (stamp-based deduplication).
Obb fit_node(const Item* begin, const Item* end, const std::vector<Eigen::Vector3d>& P,
             std::vector<uint32_t>& stamp, uint32_t gen) {
  const Eigen::Vector3d& ref = P[static_cast<size_t>(begin->v[0])];
  Eigen::Vector3d s1 = Eigen::Vector3d::Zero();
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  int m = 0;
  for (const Item* it = begin; it != end; ++it)
    for (int k = 0; k < 3; ++k) {
      const size_t v = static_cast<size_t>(it->v[k]);
      if (stamp[v] == gen) continue;
      stamp[v] = gen;
      const Eigen::Vector3d d = P[v] - ref;
      s1 += d;
      xx += d.x() * d.x();
      xy += d.x() * d.y();
      xz += d.x() * d.z();
      yy += d.y() * d.y();
      yz += d.y() * d.z();
      zz += d.z() * d.z();
      ++m;
    }
  const double inv = 1.0 / m;
  const Eigen::Vector3d md = s1 * inv;
  Eigen::Matrix3d cov;
  cov << xx * inv, xy * inv, xz * inv, xy * inv, yy * inv, yz * inv, xz * inv, yz * inv, zz * inv;
  cov -= md * md.transpose();
  const Pca3 pca = end - begin > k_accurate_min_faces ? pca3_from_covariance(ref + md, cov)
                                                      : pca3_from_covariance_direct(ref + md, cov);

  Obb box;
  box.axes = pca.axes;
  box.variances = pca.eigenvalues;
  const Eigen::Matrix3d at = pca.axes.transpose();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Item* it = begin; it != end; ++it)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d q = at * P[static_cast<size_t>(it->v[k])];
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  box.center = pca.axes * (0.5 * (lo + hi));
  box.half_extents = 0.5 * (hi - lo);
  return box;
}

void check_tree_mesh(const ObbTree& t, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                     const char* where, const char* which) {
  if (!t.empty() && (V.rows() != t.source_vertex_rows() || F.rows() != t.source_face_rows()))
    throw PreconditionError(std::string(where) + ": tree " + which + " was built on a mesh with " +
                            std::to_string(t.source_vertex_rows()) + " vertices and " +
                            std::to_string(t.source_face_rows()) + " faces, got " +
                            std::to_string(V.rows()) + " and " + std::to_string(F.rows()));
}

void check_margin(double margin, const char* where) {
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw PreconditionError(std::string(where) + ": margin must be finite and >= 0");
}

/// Simultaneous descent; fn(face_a, face_b) returns true to stop. Returns true if stopped.
template <class Fn>
bool descend(const ObbTree& a, const ObbTree& b, double margin, Fn&& fn) {
  if (a.empty() || b.empty()) return false;
  std::vector<std::pair<int, int>> stack;
  stack.reserve(128);
  stack.emplace_back(0, 0);
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    const ObbTreeNode& na = a.node(i);
    const ObbTreeNode& nb = b.node(j);
    if (!obbs_overlap(na.box, nb.box, margin)) continue;
    const bool la = na.is_leaf(), lb = nb.is_leaf();
    if (la && lb) {
      if (fn(a.leaf_face(i), b.leaf_face(j))) return true;
      continue;
    }
    const bool split_a =
        !la && (lb || na.box.half_extents.squaredNorm() >= nb.box.half_extents.squaredNorm());
    if (split_a) {
      stack.emplace_back(na.right, j);
      stack.emplace_back(na.left, j);
    } else {
      stack.emplace_back(i, nb.right);
      stack.emplace_back(i, nb.left);
    }
  }
  return false;
}

Eigen::Vector3d vtx(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int f, int k) {
  return V.row(F(f, k)).transpose();
}

}  // namespace

ObbTree ObbTree::build(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::vector<int> faces(static_cast<size_t>(F.rows()));
  for (size_t f = 0; f < faces.size(); ++f) faces[f] = static_cast<int>(f);
  return build(V, F, faces);
}

ObbTree ObbTree::build(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                       const std::vector<int>& faces) {
  require_vertices_shape("ObbTree::build", V);
  require_faces_shape("ObbTree::build", F);
  ObbTree tree;
  tree.v_rows_ = V.rows();
  tree.f_rows_ = F.rows();
  const size_t n = faces.size();
  if (n == 0) return tree;
  if (n > static_cast<size_t>(std::numeric_limits<int>::max() / 2))
    throw PreconditionError("ObbTree::build: too many faces");

  // Compact the used vertices into a contiguous row-major array P (local ids).
  const Eigen::Index nv = V.rows();
  std::vector<int> corners(3 * n);
  for (size_t i = 0; i < n; ++i) {
    const int f = faces[i];
    if (f < 0 || f >= F.rows())
      throw PreconditionError("ObbTree::build: face index " + std::to_string(f) +
                              " out of range [0, " + std::to_string(F.rows()) + ")");
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v < 0 || v >= nv)
        throw PreconditionError("ObbTree::build: face " + std::to_string(f) + " has vertex index " +
                                std::to_string(v) + " out of range [0, " + std::to_string(nv) +
                                ")");
      corners[3 * i + static_cast<size_t>(k)] = v;
    }
  }
  std::vector<Eigen::Vector3d> P;
  std::vector<int> local(3 * n);
  if (static_cast<size_t>(nv) <= 16 * corners.size()) {  // dense remap
    std::vector<int> remap(static_cast<size_t>(nv), -1);
    for (size_t c = 0; c < corners.size(); ++c) {
      int& r = remap[static_cast<size_t>(corners[c])];
      if (r < 0) {
        r = static_cast<int>(P.size());
        P.emplace_back(V.row(corners[c]).transpose());
      }
      local[c] = r;
    }
  } else {  // few faces of a big mesh: sort-based remap
    std::vector<int> uniq = corners;
    std::sort(uniq.begin(), uniq.end());
    uniq.erase(std::unique(uniq.begin(), uniq.end()), uniq.end());
    P.reserve(uniq.size());
    for (int v : uniq) P.emplace_back(V.row(v).transpose());
    for (size_t c = 0; c < corners.size(); ++c)
      local[c] =
          static_cast<int>(std::lower_bound(uniq.begin(), uniq.end(), corners[c]) - uniq.begin());
  }
  for (size_t p = 0; p < P.size(); ++p)
    if (!P[p].array().isFinite().all())
      throw PreconditionError("ObbTree::build: non-finite vertex coordinates");

  std::vector<Item> items(n);
  for (size_t i = 0; i < n; ++i) {
    Item& it = items[i];
    for (int k = 0; k < 3; ++k) it.v[k] = local[3 * i + static_cast<size_t>(k)];
    it.c = (P[static_cast<size_t>(it.v[0])] + P[static_cast<size_t>(it.v[1])] +
            P[static_cast<size_t>(it.v[2])]) /
           3.0;
    it.face = faces[i];
  }
  corners = {};
  local = {};

  std::vector<uint32_t> stamp(P.size(), 0);
  uint32_t gen = 0;
  tree.nodes_.reserve(2 * n - 1);
  tree.nodes_.emplace_back();
  tree.nodes_[0].begin = 0;
  tree.nodes_[0].end = static_cast<int>(n);
  tree.depth_ = 0;
  std::vector<std::pair<int, int>> work;  // (node, depth)
  work.reserve(64);
  work.emplace_back(0, 0);
  while (!work.empty()) {
    const auto [idx, depth] = work.back();
    work.pop_back();
    ObbTreeNode& node = tree.nodes_[static_cast<size_t>(idx)];
    Item* first = items.data() + node.begin;
    Item* last = items.data() + node.end;
    node.box = fit_node(first, last, P, stamp, ++gen);
    tree.depth_ = std::max(tree.depth_, depth);
    if (last - first == 1) continue;
    const int k = node.box.longest_axis();
    const Eigen::Vector3d axis = node.box.axes.col(k);
    const double split = axis.dot(node.box.center);
    Item* mid = std::partition(first, last, [&](const Item& it) { return axis.dot(it.c) < split; });
    if (mid == first || mid == last) {  // degenerate: split at the median centroid
      mid = first + (last - first) / 2;
      std::nth_element(first, mid, last,
                       [&](const Item& x, const Item& y) { return axis.dot(x.c) < axis.dot(y.c); });
    }
    const int left = static_cast<int>(tree.nodes_.size());
    const int begin = node.begin, end = node.end;
    const int cut = static_cast<int>(mid - items.data());
    node.left = left;
    node.right = left + 1;
    // `node` may not be used below: emplace_back could invalidate it (it does not, as capacity
    // was reserved, but keep the code independent of that).
    tree.nodes_.emplace_back();
    tree.nodes_.back().begin = begin;
    tree.nodes_.back().end = cut;
    tree.nodes_.emplace_back();
    tree.nodes_.back().begin = cut;
    tree.nodes_.back().end = end;
    work.emplace_back(left + 1, depth + 1);
    work.emplace_back(left, depth + 1);
  }
  tree.face_order_.resize(n);
  for (size_t i = 0; i < n; ++i) tree.face_order_[i] = items[i].face;
  return tree;
}

void for_each_overlapping_leaf_pair(const ObbTree& a, const ObbTree& b, double margin,
                                    const std::function<void(int face_a, int face_b)>& fn) {
  check_margin(margin, "for_each_overlapping_leaf_pair");
  descend(a, b, margin, [&](int fa, int fb) {
    fn(fa, fb);
    return false;
  });
}

bool trees_intersect(const ObbTree& a, const ObbTree& b, const Eigen::MatrixXd& V_a,
                     const Eigen::MatrixXi& F_a, const Eigen::MatrixXd& V_b,
                     const Eigen::MatrixXi& F_b) {
  check_tree_mesh(a, V_a, F_a, "trees_intersect", "a");
  check_tree_mesh(b, V_b, F_b, "trees_intersect", "b");
  return descend(a, b, 0.0, [&](int fa, int fb) {
    return tri_tri_intersection(vtx(V_a, F_a, fa, 0), vtx(V_a, F_a, fa, 1), vtx(V_a, F_a, fa, 2),
                                vtx(V_b, F_b, fb, 0), vtx(V_b, F_b, fb, 1), vtx(V_b, F_b, fb, 2))
        .intersect;
  });
}

void for_each_intersecting_face_pair(
    const ObbTree& a, const ObbTree& b, const Eigen::MatrixXd& V_a, const Eigen::MatrixXi& F_a,
    const Eigen::MatrixXd& V_b, const Eigen::MatrixXi& F_b,
    const std::function<void(int face_a, int face_b, const TriTriResult& hit)>& fn) {
  check_tree_mesh(a, V_a, F_a, "for_each_intersecting_face_pair", "a");
  check_tree_mesh(b, V_b, F_b, "for_each_intersecting_face_pair", "b");
  descend(a, b, 0.0, [&](int fa, int fb) {
    const TriTriResult r =
        tri_tri_intersection(vtx(V_a, F_a, fa, 0), vtx(V_a, F_a, fa, 1), vtx(V_a, F_a, fa, 2),
                             vtx(V_b, F_b, fb, 0), vtx(V_b, F_b, fb, 1), vtx(V_b, F_b, fb, 2));
    if (r.intersect) fn(fa, fb, r);
    return false;
  });
}

bool trees_within_distance(const ObbTree& a, const ObbTree& b, const Eigen::MatrixXd& V_a,
                           const Eigen::MatrixXi& F_a, const Eigen::MatrixXd& V_b,
                           const Eigen::MatrixXi& F_b, double gap) {
  check_margin(gap, "trees_within_distance");
  check_tree_mesh(a, V_a, F_a, "trees_within_distance", "a");
  check_tree_mesh(b, V_b, F_b, "trees_within_distance", "b");
  return descend(a, b, 0.5 * gap, [&](int fa, int fb) {
    return min_distance_between_triangles(vtx(V_a, F_a, fa, 0), vtx(V_a, F_a, fa, 1),
                                          vtx(V_a, F_a, fa, 2), vtx(V_b, F_b, fb, 0),
                                          vtx(V_b, F_b, fb, 1), vtx(V_b, F_b, fb, 2)) <= gap;
  });
}

}  // namespace partsynth

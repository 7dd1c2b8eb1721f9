// Tested by tests/graph/build_shape_graph_test.cpp (adjacency of shared-edge, intersecting and
// gapped parts).
#include "partsynth/graph/find_adjacency.h"

#include <algorithm>
#include <map>

#include "partsynth/geometry/mesh_measures.h"
#include "partsynth/geometry/obb_overlap.h"
#include "partsynth/geometry/point_triangle_distance.h"
#include "partsynth/graph/contact_candidates.h"
#include "partsynth/graph/contact_frame.h"

namespace partsynth {
namespace {

using PartPair = std::pair<int, int>;

/// (a) Pairs of parts of different labels that share a mesh edge, with their boundary vertices.
std::map<PartPair, std::vector<Eigen::Vector3d>> shared_edge_contacts(
    const Shape& shape, const std::vector<PartNode>& parts, const Eigen::VectorXi& part_of_face,
    const Eigen::MatrixXi& adj) {
  const Eigen::MatrixXi& F = shape.mesh.F;
  std::map<PartPair, std::vector<Eigen::Vector3d>> out;
  for (int f = 0; f < F.rows(); ++f) {
    const int pf = part_of_face[f];
    if (pf < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const int g = adj(f, k);
      if (g < 0) continue;
      const int pg = part_of_face[g];
      if (pg < 0 || pg == pf || parts[pf].label == parts[pg].label) continue;
      out.try_emplace(std::minmax(pf, pg));
    }
  }
  if (out.empty()) return out;
  // Boundary vertices: incident to faces of both parts (thesis §4.3.1).
  std::vector<std::pair<int, int>> vertex_part;
  vertex_part.reserve(static_cast<size_t>(F.rows()) * 3);
  for (int f = 0; f < F.rows(); ++f)
    if (part_of_face[f] >= 0)
      for (int k = 0; k < 3; ++k) vertex_part.emplace_back(F(f, k), part_of_face[f]);
  std::sort(vertex_part.begin(), vertex_part.end());
  vertex_part.erase(std::unique(vertex_part.begin(), vertex_part.end()), vertex_part.end());
  for (size_t i = 0; i < vertex_part.size();) {
    size_t j = i + 1;
    while (j < vertex_part.size() && vertex_part[j].first == vertex_part[i].first) ++j;
    for (size_t a = i; a < j; ++a)
      for (size_t b = a + 1; b < j; ++b) {
        auto it = out.find(std::minmax(vertex_part[a].second, vertex_part[b].second));
        if (it != out.end()) it->second.push_back(shape.mesh.V.row(vertex_part[i].first));
      }
    i = j;
  }
  return out;
}

}  // namespace

std::vector<AdjacencyEdge> find_adjacency(const Shape& shape, const std::vector<PartNode>& parts,
                                          const Eigen::VectorXi& part_of_face,
                                          const Eigen::MatrixXi& adjacency, double shape_diagonal,
                                          const GraphOptions& options,
                                          std::vector<std::string>& notes) {
  const Eigen::MatrixXd& V = shape.mesh.V;
  const Eigen::MatrixXi& F = shape.mesh.F;
  const int np = static_cast<int>(parts.size());
  std::map<PartPair, std::pair<AdjacencyKind, std::vector<Eigen::Vector3d>>> found;
  for (auto& [pair, pts] : shared_edge_contacts(shape, parts, part_of_face, adjacency))
    found[pair] = {AdjacencyKind::shared_edges, std::move(pts)};

  const double gap = options.gap_fraction * shape_diagonal;
  for (int a = 0; a < np; ++a)
    for (int b = a + 1; b < np; ++b) {
      if (parts[a].label == parts[b].label || found.count({a, b})) continue;
      if (!obbs_overlap(parts[a].obb, parts[b].obb, 0.5 * gap)) continue;
      const ContactCandidates cand = contact_candidates(shape.mesh, parts[a], parts[b], 0.5 * gap);
      if (cand.empty()) continue;
      // (b) Separate meshes: all triangle–triangle intersection points (Möller 1997).
      std::vector<Eigen::Vector3d> pts;
      {
        for_each_intersecting_face_pair(cand.tree_a, cand.tree_b, V, F, V, F,
                                        [&](int, int, const TriTriResult& hit) {
                                          if (hit.coplanar) {
                                            for (int i = 0; i < hit.num_points; ++i)
                                              pts.push_back(hit.points[i]);
                                          } else {
                                            pts.push_back(hit.p0);
                                            if (hit.num_points > 1) pts.push_back(hit.p1);
                                          }
                                        });
      }
      if (!pts.empty()) {
        found[{a, b}] = {AdjacencyKind::intersection, std::move(pts)};
        continue;
      }
      // (c) Near gap: midpoints of the closest pairs of triangles closer than `gap`.
      if (gap <= 0) continue;
      for_each_overlapping_leaf_pair(cand.tree_a, cand.tree_b, 0.5 * gap, [&](int fa, int fb) {
        const TriangleDistanceResult d =
            triangle_distance(V.row(F(fa, 0)), V.row(F(fa, 1)), V.row(F(fa, 2)), V.row(F(fb, 0)),
                              V.row(F(fb, 1)), V.row(F(fb, 2)));
        if (d.distance <= gap) pts.push_back(0.5 * (d.on_a + d.on_b));
      });
      if (!pts.empty()) found[{a, b}] = {AdjacencyKind::near_gap, std::move(pts)};
    }

  std::vector<AdjacencyEdge> edges;
  for (auto& [pair, kind_pts] : found) {
    AdjacencyEdge e;
    e.p = pair.first;
    e.q = pair.second;
    if (parts[e.p].label > parts[e.q].label) std::swap(e.p, e.q);
    e.kind = kind_pts.first;
    e.contact = contact_from_points(kind_pts.second, parts[e.p].obb.center - parts[e.q].obb.center);
    if (e.contact.degenerate)
      notes.push_back("parts " + std::to_string(e.p) + "–" + std::to_string(e.q) + ": " +
                      std::to_string(e.contact.num_points) +
                      " contact point(s) do not span a plane; normal taken along the part centers");
    edges.push_back(std::move(e));
  }
  std::sort(edges.begin(), edges.end(), [](const AdjacencyEdge& x, const AdjacencyEdge& y) {
    return std::minmax(x.p, x.q) < std::minmax(y.p, y.q);
  });
  return edges;
}

}  // namespace partsynth

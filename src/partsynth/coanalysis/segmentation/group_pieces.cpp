// Tested by tests/coanalysis/segmentation/auto_segmentation_test.cpp (through the auto
// segmentation).
#include "partsynth/coanalysis/segmentation/group_pieces.h"

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <utility>

#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {

Pieces group_pieces(const PreparedShape& p, int max_pieces) {
  const int nf = p.mesh.num_faces();
  const int np = p.num_parts;
  Pieces out;
  const Eigen::VectorXd area = face_areas(p.mesh.V, p.mesh.F);
  std::vector<double> part_area(static_cast<size_t>(np), 0.0);
  std::vector<int> part_faces(static_cast<size_t>(np), 0);
  for (int f = 0; f < nf; ++f) {
    part_area[static_cast<size_t>(p.part[f])] += area[f];
    ++part_faces[static_cast<size_t>(p.part[f])];
  }
  std::vector<int> root(static_cast<size_t>(np));
  std::iota(root.begin(), root.end(), 0);
  if (np > max_pieces) {
    // Gap between two parts: the shortest bridge edge joining them.
    std::vector<int> vertex_part(static_cast<size_t>(p.mesh.num_vertices()), -1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) vertex_part[static_cast<size_t>(p.mesh.F(f, k))] = p.part[f];
    std::vector<std::map<int, double>> gap(static_cast<size_t>(np));
    for (const GraphEdge& e : p.bridges) {
      const int a = vertex_part[static_cast<size_t>(e.a)],
                b = vertex_part[static_cast<size_t>(e.b)];
      if (a < 0 || b < 0 || a == b) continue;
      for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
        auto [it, fresh] = gap[static_cast<size_t>(x)].emplace(y, e.length);
        if (!fresh) it->second = std::min(it->second, e.length);
      }
    }
    // Smallest piece first (by area, then id); merge it into its closest neighbour.
    std::set<std::pair<double, int>> queue;
    for (int i = 0; i < np; ++i) queue.emplace(part_area[static_cast<size_t>(i)], i);
    int count = np;
    while (count > max_pieces && !queue.empty()) {
      const int s = queue.begin()->second;
      queue.erase(queue.begin());
      auto& ns = gap[static_cast<size_t>(s)];
      if (ns.empty()) continue;  // isolated (cannot happen with bridges; stays its own piece)
      int into = -1;
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [u, g] : ns)
        if (g < best || (g == best && into >= 0 &&
                         part_area[static_cast<size_t>(u)] > part_area[static_cast<size_t>(into)]))
          best = g, into = u;
      queue.erase({part_area[static_cast<size_t>(into)], into});
      for (const auto& [u, g] : ns) {
        gap[static_cast<size_t>(u)].erase(s);
        if (u == into) continue;
        auto [it, fresh] = gap[static_cast<size_t>(into)].emplace(u, g);
        if (!fresh) it->second = std::min(it->second, g);
        gap[static_cast<size_t>(u)][into] = it->second;
      }
      ns.clear();
      root[static_cast<size_t>(s)] = into;
      part_area[static_cast<size_t>(into)] += part_area[static_cast<size_t>(s)];
      part_faces[static_cast<size_t>(into)] += part_faces[static_cast<size_t>(s)];
      queue.emplace(part_area[static_cast<size_t>(into)], into);
      --count;
      ++out.grouped;
    }
  }
  const auto find = [&](int s) {
    while (root[static_cast<size_t>(s)] != s) s = root[static_cast<size_t>(s)];
    return s;
  };
  std::vector<int> id(static_cast<size_t>(np), -1);
  out.piece.resize(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const int r = find(p.part[f]);
    if (id[static_cast<size_t>(r)] < 0) {
      id[static_cast<size_t>(r)] = out.count++;
      out.area.push_back(part_area[static_cast<size_t>(r)]);
      out.faces.push_back(part_faces[static_cast<size_t>(r)]);
    }
    out.piece[static_cast<size_t>(f)] = id[static_cast<size_t>(r)];
  }
  return out;
}

}  // namespace partsynth

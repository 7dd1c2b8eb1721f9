// Tested by tests/synth/remix_glb_test.cpp (the symmetric pairs of a remixed shape found again).
#include "partsynth/synth/remix/check_symmetry.h"

#include <numeric>

#include "partsynth/geometry/obb.h"
#include "partsynth/graph/find_symmetry.h"

namespace partsynth {

CheckResult check_symmetry(const PartLayout& L, const GraphOptions& options, int max_lost) {
  CheckResult c = start_check("symmetry", max_lost);
  std::vector<PartNode> parts(static_cast<size_t>(L.num_parts()));
  for (int p = 0; p < L.num_parts(); ++p) {
    PartNode& n = parts[static_cast<size_t>(p)];
    n.label = L.part_labels[static_cast<size_t>(p)];
    n.component = p;
    n.faces = L.part_faces[static_cast<size_t>(p)];
    const std::vector<int> verts = L.part_vertices(p);
    Eigen::MatrixXd pts(static_cast<Eigen::Index>(verts.size()), 3);
    for (size_t i = 0; i < verts.size(); ++i)
      pts.row(static_cast<Eigen::Index>(i)) = L.mesh.V.row(verts[i]);
    if (!verts.empty()) n.obb = obb_from_points(pts);
  }
  std::vector<int> group(parts.size());
  std::iota(group.begin(), group.end(), 0);
  auto find = [&](int x) {
    while (group[static_cast<size_t>(x)] != x)
      x = group[static_cast<size_t>(x)] = group[static_cast<size_t>(group[static_cast<size_t>(x)])];
    return x;
  };
  if (!L.symmetry.empty())
    for (const SymmetryEdge& s : find_symmetry(L.mesh, parts, L.diagonal, options))
      group[static_cast<size_t>(find(s.a))] = find(s.b);
  nlohmann::json lost = nlohmann::json::array();
  for (const auto& [a, b] : L.symmetry)
    if (find(a) != find(b)) lost.push_back({a, b});
  c.value = static_cast<double>(lost.size());
  c.detail = {{"expected", L.symmetry.size()}, {"lost", lost}};
  decide(c);
  return c;
}

}  // namespace partsynth

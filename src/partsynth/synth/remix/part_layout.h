#pragma once
/// A shape as the plausibility checks of a remix see it: one mesh, its parts (faces and labels),
/// which parts are adjacent and which are meant to be symmetric, and one OBB tree per part.
#include <utility>
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/explore/session_shape.h"
#include "partsynth/geometry/obb_tree.h"

namespace partsynth {

struct PartLayout {
  Mesh mesh;
  std::vector<std::vector<int>> part_faces;    ///< per part, ascending face indices
  std::vector<int> part_labels;                ///< per part
  std::vector<std::pair<int, int>> adjacency;  ///< adjacent part pairs (a < b)
  std::vector<std::pair<int, int>> symmetry;   ///< part pairs meant to be symmetric (a < b)
  std::vector<ObbTree> trees;                  ///< per part, over its faces
  double diagonal = 0.0;                       ///< bounding-box diagonal of the faces in use

  int num_parts() const { return static_cast<int>(part_faces.size()); }
  /// Distinct vertices of part p, ascending.
  std::vector<int> part_vertices(int p) const;
  /// The unit of relative lengths: the diagonal (1 for an empty layout).
  double unit() const { return diagonal > 0 ? diagonal : 1.0; }
  /// True when parts a and b are adjacent.
  bool adjacent(int a, int b) const;
};

/// The layout of a session shape: its parts, adjacency edges and symmetry edges (the graph the
/// exchanges left), OBB trees built over each part's faces.
PartLayout part_layout(const SessionShape& shape);

}  // namespace partsynth

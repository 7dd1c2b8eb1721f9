#pragma once
/// Bottom-level parts of the shape graph (thesis §4.3.1): connected regions of same-label faces.
#include <vector>

#include "partsynth/core/shape.h"

namespace partsynth {

/// A part: a maximal set of faces with one label, connected through shared mesh edges
/// within one component.
struct Part {
  int label = -1;          ///< label index (-1 = unlabeled faces form parts too)
  int component = 0;       ///< component id of its faces
  std::vector<int> faces;  ///< face indices, ascending
};

/// Split a shape into parts by breadth-first search over shared edges between faces of equal
/// label and component (thesis §4.3.1). Faces with `usable[f] == 0` (degenerate or duplicate,
/// see core/mesh_check.h) are left out of every part; pass nullptr to use all faces.
/// Parts are ordered by their smallest face index. Every usable face is in exactly one part.
/// @param part_of_face  if non-null, receives #F part indices (-1 for faces left out).
/// @param adjacency  face_adjacency(F) (geometry/mesh_measures.h) when the caller has it already;
///                   computed here otherwise. Faces around a non-manifold edge are chained by it
///                   and so still end up in one part when they share label and component.
std::vector<Part> find_parts(const Shape& shape, const Eigen::VectorXi* usable = nullptr,
                             Eigen::VectorXi* part_of_face = nullptr,
                             const Eigen::MatrixXi* adjacency = nullptr);

}  // namespace partsynth

#pragma once
/// The faces of two parts that can touch each other, with OBB trees over just those faces.
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/obb.h"
#include "partsynth/geometry/obb_tree.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Faces of `faces` whose triangle's bounding box in `box`'s frame overlaps the box grown by
/// `margin` (a conservative test: every face that intersects the grown box is kept).
std::vector<int> faces_near_box(const Mesh& mesh, const std::vector<int>& faces, const Obb& box,
                                double margin);

/// The parts of a pair reduced to the faces near the other part, and OBB trees over those faces
/// (thesis §4.3.1's OBB trees, restricted to where a contact can be: building trees over whole
/// parts was most of the graph construction's time).
struct ContactCandidates {
  std::vector<int> faces_a, faces_b;
  ObbTree tree_a, tree_b;
  bool empty() const { return faces_a.empty() || faces_b.empty(); }
};

/// Candidates of parts a and b for contacts within `margin` of each other (margin >= 0).
ContactCandidates contact_candidates(const Mesh& mesh, const PartNode& a, const PartNode& b,
                                     double margin);

}  // namespace partsynth

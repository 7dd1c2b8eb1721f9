#pragma once
/// Merging of same-label parts whose OBB trees intersect (thesis §4.3.1).
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Merge same-label parts whose triangles intersect (OBB-tree descent + Möller test, thesis
/// §4.3.1: "many small disconnected parts that are close to each other and should really be treated
/// as a single larger part"). Merging is transitive. Returns the number of merges; `parts` and
/// `part_of_face` are updated, and the OBBs of merged parts recomputed. Part order: by smallest
/// face.
int merge_intersecting_parts(const Mesh& mesh, std::vector<PartNode>& parts,
                             Eigen::VectorXi& part_of_face);

}  // namespace partsynth

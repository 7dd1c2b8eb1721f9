#pragma once
/// Symmetry edges between parts of one label (thesis §4.3.1, after Jiang et al. 2012).
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/graph/graph_options.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Symmetry edges between same-label parts (thesis §4.3.1). For each pair (a, b) whose sorted OBB
/// half extents agree within options.symmetry_extent_tolerance ("eigenvectors similar in length"),
/// three candidate transforms are built from the part centers — translation by c_b − c_a;
/// reflection across the bisecting plane of c_a, c_b; rotation about the axis of the circle
/// through c_a, c_b and the center of a third same-label part — and the pair is symmetric under a
/// transform when the transformed center lands on c_b (within tolerance) and sample points of a,
/// transformed, lie on average within options.symmetry_tolerance · shape_diagonal of b's
/// vertices (a geometric check that does not rely on the possibly unstable OBB axes). The
/// transform with the smallest error is recorded. Edges are sorted by (a, b).
std::vector<SymmetryEdge> find_symmetry(const Mesh& mesh, const std::vector<PartNode>& parts,
                                        double shape_diagonal, const GraphOptions& options);

}  // namespace partsynth

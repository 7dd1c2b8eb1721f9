#pragma once
/// Symmetry edges between parts of one label (thesis §4.3.1, after Jiang et al. 2012).
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/graph/graph_options.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Symmetry edges between same-label parts (thesis §4.3.1). For each pair (a, b) whose sorted OBB
/// half extents agree within options.symmetry_extent_tolerance of the larger part's largest half
/// extent ("eigenvectors similar in length"), three candidate transforms are built from the part
/// centers — translation by c_b − c_a; reflection across the bisecting plane of c_a, c_b;
/// rotation about the axis of the circle through c_a, c_b and the center of a third same-label
/// part — and the pair is symmetric under a transform T when T(c_a) lands on c_b (within
/// tolerance) and keeps up (GraphOptions::up: mirror planes and rotation axes within
/// options.symmetry_up_tolerance_degrees of vertical; translations always), and both sample points
/// of a mapped by T and sample points of b mapped by T⁻¹ lie on average within
/// options.symmetry_tolerance · shape_diagonal of the other part's vertices (a geometric check that
/// does not rely on the possibly unstable OBB axes; both ways, so a part that fits inside a larger
/// one is not taken for its mirror image). The transform with the smallest error (the larger of the
/// two directions) is recorded. Edges are sorted by (a, b).
///
/// Modelled parts that are meant to be symmetric are rarely equal: on the COSEG chairs the four
/// legs of a chair differ by up to 19 % of their size in an OBB extent (a back leg that reaches
/// higher, legs of different thickness), at two-way errors below 0.9 of the tolerance; the
/// extent tolerance (25 % of the part's size) lets the geometric test decide such pairs, so the
/// four legs of every four-legged COSEG chair form one symmetry group.
std::vector<SymmetryEdge> find_symmetry(const Mesh& mesh, const std::vector<PartNode>& parts,
                                        double shape_diagonal, const GraphOptions& options);

}  // namespace partsynth

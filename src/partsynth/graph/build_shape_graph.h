#pragma once
/// The whole shape-graph construction of thesis §4.3.1 for one shape.
#include "partsynth/core/shape.h"
#include "partsynth/graph/graph_options.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Build the shape graph of a labeled shape (thesis §4.3.1): parts by breadth-first search over
/// shared edges (graph/parts.h, degenerate and duplicate faces left out), PCA OBBs, merging of
/// intersecting same-label parts, adjacency with contacts (graph/find_adjacency.h) and symmetry
/// (graph/find_symmetry.h). Never throws on valid meshes; what it skips is in graph.notes.
/// @param part_of_face  if non-null receives #F part indices (−1 for faces in no part).
ShapeGraph build_shape_graph(const Shape& shape, const GraphOptions& options = {},
                             Eigen::VectorXi* part_of_face = nullptr);

}  // namespace partsynth

#pragma once
/// The whole shape-graph construction of thesis §4.3.1 for one shape.
#include <string>
#include <vector>

#include "partsynth/core/shape.h"
#include "partsynth/graph/graph_options.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// The parts of the shape graph alone, as build_shape_graph makes them: parts by breadth-first
/// search over shared edges (degenerate and duplicate faces left out), their PCA OBBs and, with
/// options.merge_intersecting_parts, intersecting same-label parts merged — no adjacency, no
/// symmetry. `info` counts these, so its parts per label are the ones `analyze` works with.
/// @param part_of_face  if non-null receives #F part indices (−1 for faces in no part).
/// @param notes  if non-null, what was left out or merged is appended (as ShapeGraph::notes).
/// @param adjacency  face_adjacency(F) when the caller has it; computed otherwise.
std::vector<PartNode> shape_graph_parts(const Shape& shape, const GraphOptions& options = {},
                                        Eigen::VectorXi* part_of_face = nullptr,
                                        std::vector<std::string>* notes = nullptr,
                                        const Eigen::MatrixXi* adjacency = nullptr);

/// Build the shape graph of a labeled shape (thesis §4.3.1): parts by breadth-first search over
/// shared edges (graph/parts.h, degenerate and duplicate faces left out), PCA OBBs, merging of
/// intersecting same-label parts, adjacency with contacts (graph/find_adjacency.h) and symmetry
/// (graph/find_symmetry.h). Never throws on valid meshes; what it skips is in graph.notes.
/// @param part_of_face  if non-null receives #F part indices (−1 for faces in no part).
ShapeGraph build_shape_graph(const Shape& shape, const GraphOptions& options = {},
                             Eigen::VectorXi* part_of_face = nullptr);

}  // namespace partsynth

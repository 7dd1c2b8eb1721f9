#pragma once
/// Adjacency edges and contacts between parts of different labels (thesis §4.3.1).
#include <string>
#include <vector>

#include "partsynth/core/shape.h"
#include "partsynth/graph/graph_options.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Find the adjacency edges between parts of different labels, with their contacts:
/// (a) parts that share mesh edges: contact points are the boundary vertices (incident to faces of
///     both parts); (b) parts that do not share edges but whose triangles intersect (separate
///     meshes): OBB-tree traversal plus Möller's test, the intersection points as contact points;
/// (c) otherwise parts closer than options.gap_fraction · shape diagonal: the midpoints of the
///     closest point pairs of nearby triangles as contact points ("near gap").
/// Edges are oriented label(p) < label(q) and sorted by (p, q).
/// @param part_of_face  #F part index per face (−1 for faces in no part).
/// @param adjacency  face_adjacency(F) of the shape.
std::vector<AdjacencyEdge> find_adjacency(const Shape& shape, const std::vector<PartNode>& parts,
                                          const Eigen::VectorXi& part_of_face,
                                          const Eigen::MatrixXi& adjacency, double shape_diagonal,
                                          const GraphOptions& options,
                                          std::vector<std::string>& notes);

}  // namespace partsynth

#pragma once
/// Geodesic distances approximated on the vertex graph of a triangle mesh (Dijkstra over mesh
/// edges weighted by their Euclidean length), as the thesis's C# code does (§5.1: "a priority
/// queue … used in Dijkstra's algorithm for the computation of the geodesic distances"). Used by
/// the co-analysis features (thesis §3.1.1: AGD, Shape Context, distance from the base).
#include <vector>

#include <Eigen/Core>

namespace partsynth {

/// An undirected edge between vertices a and b with a length >= 0.
struct GraphEdge {
  int a = 0, b = 0;
  double length = 0;
};

/// Undirected weighted graph on #V vertices in compressed sparse row form: the neighbours of
/// vertex v are targets[offsets[v] .. offsets[v+1]) with lengths alongside.
struct VertexGraph {
  std::vector<int> offsets;  ///< #V + 1
  std::vector<int> targets;
  std::vector<double> lengths;
  int num_vertices() const { return offsets.empty() ? 0 : static_cast<int>(offsets.size()) - 1; }
};

/// The graph of the mesh edges (each edge once, repeated-vertex edges dropped, non-manifold
/// edges kept once), edge length = Euclidean distance, plus the `extra` edges (e.g. bridges
/// between components). Vertices used by no face have no edges.
/// @param V #V by 3, @param F #F by 3 with indices in [0, #V).
/// @throws PreconditionError on wrong shapes or indices out of range.
VertexGraph mesh_edge_graph(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const std::vector<GraphEdge>& extra = {});

/// Shortest-path distances from the nearest of `sources` to every vertex (multi-source Dijkstra,
/// binary heap); +infinity for unreachable vertices. Sources out of range are ignored.
Eigen::VectorXd dijkstra_distances(const VertexGraph& graph, const std::vector<int>& sources);

/// Connected components of the graph: #V ids numbered 0.. in order of their lowest vertex.
Eigen::VectorXi graph_components(const VertexGraph& graph, int* count = nullptr);

}  // namespace partsynth

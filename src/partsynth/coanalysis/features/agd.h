#pragma once
/// Average geodesic distance (AGD; thesis §3.1.1, Hilaga et al. 2001 "Topology matching for
/// fully automatic similarity estimation of 3D shapes"): the mean geodesic distance from a
/// point to all other points of the surface.
///
/// Approximation: geodesic distance = shortest path on the vertex graph (geodesic_graph.h, mesh
/// edges plus bridges between components; Dijkstra overestimates the true geodesic by a few
/// percent on irregular triangulations), and the mean over "all other points" is estimated from
/// S sample points — vertices picked by farthest-point sampling in space — each weighted by the
/// surface area of its geodesic Voronoi cell, so AGD(v) ≈ Σ_s w_s d(s, v) / Σ_s w_s. With
/// S = #V sources and cells = vertex areas this is the exact area-weighted all-pairs average on
/// the graph (tests compare against it).
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/mesh_geodesics.h"

namespace partsynth {

/// Distances from sample vertices to every vertex.
struct GeodesicSamples {
  std::vector<int> sources;   ///< S sample vertex ids
  Eigen::MatrixXd distances;  ///< S by #V graph distances (0 for vertices used by no face)
  Eigen::VectorXd weights;    ///< S area fractions of the samples' Voronoi cells (sum 1)
};

/// Farthest-point sample min(count, #referenced vertices) vertices (Euclidean, starting from the
/// vertex farthest from the centroid; deterministic) and run Dijkstra from each (in parallel).
/// @param graph  connected_vertex_graph(mesh) (any graph over the mesh's vertices works).
GeodesicSamples sample_geodesics(const Mesh& mesh, const VertexGraph& graph, int count);

/// Dijkstra from every face vertex (the exact graph AGD; O(V² log V), for tests and tiny meshes).
GeodesicSamples all_geodesics(const Mesh& mesh, const VertexGraph& graph);

/// Per-vertex AGD estimate Σ_s w_s d(s, v), #V (unnormalized, in mesh units).
Eigen::VectorXd vertex_agd(const GeodesicSamples& samples);

/// The "agd" feature: per face the mean of its corners' AGD, divided by the largest face value
/// (so shapes of different sizes compare: values in [0, 1], scale invariant). #F.
Eigen::VectorXd agd_feature(const Mesh& mesh, const GeodesicSamples& samples);

}  // namespace partsynth

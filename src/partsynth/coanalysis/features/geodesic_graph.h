#pragma once
/// The vertex graph on which the geodesic features (thesis §3.1.1: AGD, Shape Context, distance
/// from the base) are computed: the mesh edges, plus bridge edges joining the mesh's connected
/// components, so that a shape made of separate parts (a chair whose legs are separate meshes,
/// as most COSEG and PSB chairs are) gets one distance field over the whole shape.
#include <Eigen/Core>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/mesh_geodesics.h"

namespace partsynth {

/// The mesh-edge graph of `mesh` (mesh_edge_graph) with the proximity edges of
/// bridge_components (preparation/bridge_components.h) between its components: coincident
/// vertices, the minimum spanning forest of the components over nearest-neighbour pairs, and a
/// closest-pair edge for any group still apart. Vertices used by no face stay isolated. Every
/// face vertex is then reachable from every other.
/// Precondition: a valid mesh (indices in range).
VertexGraph connected_vertex_graph(const Mesh& mesh);

/// Per vertex: 1 when some face uses it.
Eigen::VectorXi referenced_vertices(const Mesh& mesh);

/// Barycentric vertex areas: a third of the area of every incident face, #V.
Eigen::VectorXd vertex_areas(const Mesh& mesh);

}  // namespace partsynth

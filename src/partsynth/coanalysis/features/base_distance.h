#pragma once
/// Geodesic distance from the base of the shape (thesis §3.1.1 after Sidi et al. 2011): graph
/// distance (geodesic_graph.h: mesh edges plus bridges between components, so the seat of a
/// chair whose legs are separate meshes is reached through the legs) from the lowest vertices
/// along the up axis — every vertex within `height_fraction` of the height range above the
/// lowest one — per face the mean of its corners, divided by the largest face value (values in
/// [0, 1], scale invariant). Assumes upright shapes.
#include <Eigen/Core>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/mesh_geodesics.h"

namespace partsynth {

/// #F values in [0, 1]. @param graph  connected_vertex_graph(mesh); @param up  non-zero.
Eigen::VectorXd base_distance_feature(const Mesh& mesh, const VertexGraph& graph,
                                      const Eigen::Vector3d& up, double height_fraction = 0.01);

}  // namespace partsynth

// Tested by tests/coanalysis/features/geodesics_test.cpp (the bridged vertex graph).
#include "partsynth/coanalysis/features/geodesic_graph.h"

#include <Eigen/Geometry>

#include "partsynth/coanalysis/preparation/bridge_components.h"

namespace partsynth {

Eigen::VectorXi referenced_vertices(const Mesh& mesh) {
  Eigen::VectorXi r = Eigen::VectorXi::Zero(mesh.num_vertices());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) r[mesh.F(f, k)] = 1;
  return r;
}

Eigen::VectorXd vertex_areas(const Mesh& mesh) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d p0 = mesh.V.row(mesh.F(f, 0)), p1 = mesh.V.row(mesh.F(f, 1)),
                          p2 = mesh.V.row(mesh.F(f, 2));
    const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    for (int k = 0; k < 3; ++k) a[mesh.F(f, k)] += area / 3.0;
  }
  return a;
}

VertexGraph connected_vertex_graph(const Mesh& mesh) {
  return mesh_edge_graph(mesh.V, mesh.F, bridge_components(mesh));
}

}  // namespace partsynth

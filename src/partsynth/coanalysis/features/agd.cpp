// Tested by tests/coanalysis/features/geodesics_test.cpp (sampled AGD against exact geodesics).
#include "partsynth/coanalysis/features/agd.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "partsynth/coanalysis/features/geodesic_graph.h"

namespace partsynth {
namespace {

/// Voronoi-cell area weights of the samples; vertex counts when the mesh has no area.
Eigen::VectorXd cell_weights(const Mesh& mesh, const Eigen::MatrixXd& D) {
  const Eigen::VectorXi used = referenced_vertices(mesh);
  Eigen::VectorXd area = vertex_areas(mesh);
  if (!(area.sum() > 0)) area = used.cast<double>();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(D.rows());
  for (Eigen::Index v = 0; v < D.cols(); ++v) {
    if (!used[v]) continue;
    Eigen::Index s;
    D.col(v).minCoeff(&s);
    w[s] += area[v];
  }
  const double total = w.sum();
  if (total > 0) return w / total;
  return Eigen::VectorXd::Constant(D.rows(), D.rows() ? 1.0 / double(D.rows()) : 0.0);
}

GeodesicSamples run_sources(const Mesh& mesh, const VertexGraph& graph, std::vector<int> sources) {
  GeodesicSamples out;
  out.sources = std::move(sources);
  const int S = static_cast<int>(out.sources.size());
  out.distances.resize(S, mesh.num_vertices());
  tbb::parallel_for(0, S, [&](int s) {
    Eigen::VectorXd d = dijkstra_distances(graph, {out.sources[s]});
    for (Eigen::Index v = 0; v < d.size(); ++v)
      if (!std::isfinite(d[v])) d[v] = 0;
    out.distances.row(s) = d.transpose();
  });
  out.weights = cell_weights(mesh, out.distances);
  return out;
}

}  // namespace

GeodesicSamples sample_geodesics(const Mesh& mesh, const VertexGraph& graph, int count) {
  const Eigen::VectorXi used = referenced_vertices(mesh);
  std::vector<int> ids;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (used[v]) ids.push_back(v);
  const int n = static_cast<int>(ids.size());
  const int S = std::max(0, std::min(count, n));
  std::vector<int> sources;
  if (S > 0) {
    Eigen::MatrixXd P(n, 3);
    for (int i = 0; i < n; ++i) P.row(i) = mesh.V.row(ids[i]);
    const Eigen::RowVector3d c = P.colwise().mean();
    Eigen::Index first;
    (P.rowwise() - c).rowwise().squaredNorm().maxCoeff(&first);
    Eigen::VectorXd dmin = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    Eigen::Index next = first;
    for (int s = 0; s < S; ++s) {
      sources.push_back(ids[next]);
      dmin = dmin.cwiseMin((P.rowwise() - P.row(next)).rowwise().squaredNorm());
      dmin.maxCoeff(&next);
    }
  }
  return run_sources(mesh, graph, std::move(sources));
}

GeodesicSamples all_geodesics(const Mesh& mesh, const VertexGraph& graph) {
  const Eigen::VectorXi used = referenced_vertices(mesh);
  std::vector<int> ids;
  for (int v = 0; v < mesh.num_vertices(); ++v)
    if (used[v]) ids.push_back(v);
  return run_sources(mesh, graph, std::move(ids));
}

Eigen::VectorXd vertex_agd(const GeodesicSamples& samples) {
  if (samples.distances.rows() == 0) return Eigen::VectorXd::Zero(samples.distances.cols());
  return samples.distances.transpose() * samples.weights;
}

Eigen::VectorXd agd_feature(const Mesh& mesh, const GeodesicSamples& samples) {
  const Eigen::VectorXd a = vertex_agd(samples);
  Eigen::VectorXd f(mesh.num_faces());
  for (Eigen::Index i = 0; i < mesh.F.rows(); ++i)
    f[i] = (a[mesh.F(i, 0)] + a[mesh.F(i, 1)] + a[mesh.F(i, 2)]) / 3.0;
  const double m = f.size() ? f.maxCoeff() : 0.0;
  if (m > 0 && std::isfinite(m)) f /= m;
  for (Eigen::Index i = 0; i < f.size(); ++i)
    if (!std::isfinite(f[i])) f[i] = 0;
  return f;
}

}  // namespace partsynth

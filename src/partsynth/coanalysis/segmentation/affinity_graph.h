#pragma once
/// The weighted face graph the spectral segmentations cut (thesis §2.4, §4.2.2, 3D-NCuts): the
/// dual graph with affinities that make short cuts along concave creases cheap.
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/shape.h"
#include "partsynth/geometry/dual_graph.h"

namespace partsynth {

/// How dual-graph edges become affinities (Katz & Tal 2003, Golovinskiy & Funkhouser 2008):
///   d(e) = η (1 − cos θ) for convex (ridge) edges, (1 − cos θ) for concave (valley) edges,
///   w(e) = (ℓ(e) / mean ℓ) · exp(−d(e) / (δ · mean d)),
/// θ the dihedral angle, ℓ the shared edge length. Concave edges therefore get small affinities
/// and are cut cheaply; convex edges are discounted by η. The total cut weight is then a
/// boundary length weighted by how little the boundary follows a crease.
struct AffinityOptions {
  /// η: how much a convex bend counts compared with a concave one. 0.03 and δ = 3 were the
  /// best of a small grid on the PSB (η ∈ {0.01, 0.03, 0.06, 0.15, 0.4}, δ ∈ {0.3, 1, 2, 3, 4,
  /// 6, 12}; Rand Index error on every 4th mesh), see docs/BENCHMARKS.md.
  double convex_eta = 0.03;
  double delta = 3.0;  ///< δ: scales the mean angular distance in the exponent
  /// Floor of every affinity, relative to the mean length term: keeps each component's graph
  /// connected numerically (a weight of exactly 0 would split it).
  double min_weight = 1e-6;
  /// Faces of different Shape::components are never connected (mesh objects stay separate).
  bool respect_components = true;
};

/// The face graph in compressed rows (symmetric: each edge appears in both rows).
struct AffinityGraph {
  int n = 0;
  std::vector<int> offset;    ///< n + 1 row starts into nbr / w
  std::vector<int> nbr;       ///< neighbour face per entry
  std::vector<double> w;      ///< affinity per entry (> 0)
  std::vector<double> len;    ///< shared edge length per entry, over the mean edge length
  Eigen::VectorXd degree;     ///< row sums of w (0 for isolated faces)
  Eigen::VectorXd area;       ///< face areas
  Eigen::VectorXi component;  ///< connected component of each face in this graph
  int num_components = 0;
};

/// Build the affinity graph of `shape` (parallel edges of the dual graph are summed).
AffinityGraph affinity_graph(const Shape& shape, const DualGraph& dual,
                             const AffinityOptions& options = {});

/// The same graph with every affinity multiplied by factor(f0, f1) (> 0), e.g. to also separate
/// faces of different thickness; degrees recomputed.
template <typename Factor>
void scale_affinities(AffinityGraph& g, Factor factor) {
  for (int i = 0; i < g.n; ++i) {
    double d = 0;
    for (int k = g.offset[i]; k < g.offset[i + 1]; ++k) {
      g.w[k] *= factor(i, g.nbr[k]);
      d += g.w[k];
    }
    g.degree[i] = d;
  }
}

}  // namespace partsynth

#pragma once
/// Affinities of segment pairs (thesis §4.2.3, eq. 4.3) on the sparse neighbour graph
/// (neighbor_graph.h): a pair has an affinity when one of its segments is among the other's
/// nearest neighbours (the union, so the matrix is symmetric); every other affinity is 0.
#include <Eigen/SparseCore>

#include "partsynth/coanalysis/clustering/neighbor_graph.h"

namespace partsynth {

/// A_ij = exp(−d_ij / (2σ²)) with σ² the variance of the distances of the graph's pairs (eq. 4.3;
/// the thesis takes the variance over all pairs, which on a complete graph this is). The thesis
/// writes d, not d², in the exponent; this follows it (a Laplacian-like kernel that decays more
/// slowly for large d). When the variance is 0 (all distances equal, or fewer than 2 pairs) every
/// affinity of the graph is 1. The diagonal is 0, as in Ng–Jordan–Weiss spectral clustering
/// (thesis §2.4: self-similarity carries no information).
/// @return n × n symmetric, entries in (0, 1] on the graph's pairs
Eigen::SparseMatrix<double> gaussian_affinity(const NeighborGraph& g);

/// Self-tuning affinity with local scaling (Zelnik-Manor & Perona 2004):
///   A_ij = exp(−d_ij² / (σ_i σ_j)),  σ_i = distance from i to its `neighbors`-th nearest other
///   node
/// (its last one when it has fewer). One global σ (eq. 4.3) is dominated by the spread of the whole
/// collection: segments of a dense cluster (seats, which all look alike) are then nearly equally
/// similar to everything near them, while a sparse cluster's segments (backs, legs of varied
/// chairs) are barely linked to each other. σ_i adapts the kernel to the density around each
/// segment, so both kinds of cluster stay internally connected (on the 23 COSEG chairs accuracy
/// without refinement 0.836 → 0.886, docs/BENCHMARKS.md "Co-analysis"). σ_i is floored at 1e-12
/// (coincident segments); pairs at distance 0 get affinity 1.
/// @param neighbors  k >= 1 (7 is Zelnik-Manor & Perona's choice)
/// @return n × n symmetric, entries in [0, 1] on the graph's pairs, zero diagonal
/// @throws PreconditionError when neighbors < 1
Eigen::SparseMatrix<double> local_scaling_affinity(const NeighborGraph& g, int neighbors);

}  // namespace partsynth

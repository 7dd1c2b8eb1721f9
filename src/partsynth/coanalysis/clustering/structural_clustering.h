#pragma once
/// Segment clustering, second option of thesis §4.2.3 (after Laga et al. 2013): the histogram
/// option's geometric distance combined with a structural distance read from each shape's
/// hierarchical graph (structural_graph.h), then the same Gaussian affinity and normalized cuts.
///
/// Structural distance of segments i, j (simplified from Laga et al.'s graph-based similarity to
/// one ring of the graph):
///   d_T(i,j)² = d_N(i,j)² + d_G(i,j)² + d_E(i,j)²
/// - d_N: eq. 4.2 between the *neighbour context* histograms — per feature the area-weighted mean
///   of the histograms of the adjacent segments (similarity of neighbours); a segment without
///   neighbours uses its own histograms;
/// - d_G: eq. 4.2 between the histograms of the enclosing group nodes (level 1, e.g. "all four
///   legs"); a segment outside any group uses its own histograms;
/// - d_E: Euclidean distance of the edge-type profiles (log(1 + #adjacency edges),
///   log(1 + #symmetry edges), log(1 + size of the enclosing group)) — similarity of edge types.
/// Combined: d(i,j) = sqrt((1 − β) d_S(i,j)² + β d_T(i,j)²), β = structure_weight.
/// Clustered like the histogram option: the sparse neighbour graph under d (its embedding
/// concatenates the four terms' embeddings, weighted as in d), local-scaling affinity,
/// normalized cuts with supported labels.
#include <memory>

#include "partsynth/coanalysis/clustering/clustering_algorithm.h"
#include "partsynth/coanalysis/clustering/histogram_clustering.h"
#include "partsynth/coanalysis/clustering/structural_graph.h"

namespace partsynth {

struct StructuralClusteringOptions {
  HistogramClusteringOptions histogram;
  StructuralGraphOptions graph;
  double structure_weight = 0.5;  ///< β in [0, 1]: 0 is the histogram option
};

/// The combined geometric + structural distance described above, for any pair of segments.
class StructuralMetric {
 public:
  StructuralMetric(const HistogramMetric& own, HistogramMetric context, HistogramMetric group,
                   Eigen::MatrixXd profile, double beta);
  double operator()(int i, int j) const;
  /// Per segment √(1−β)·(own embedding), √β·(context, group embeddings, edge profile).
  Eigen::MatrixXd embedding() const;

 private:
  const HistogramMetric* own_;
  HistogramMetric context_, group_;
  Eigen::MatrixXd profile_;
  double beta_;
};

/// The structural metric of the collection's segments (builds every shape's structural graph).
/// @throws PreconditionError for structure_weight outside [0, 1].
StructuralMetric structural_metric(const ClusteringInput& input, const SegmentDistances& sd,
                                   const StructuralClusteringOptions& options);

/// The `structural` clustering algorithm. @throws PreconditionError as the histogram option, and
/// for structure_weight outside [0, 1].
std::unique_ptr<ClusteringAlgorithm> make_structural_clustering(
    const StructuralClusteringOptions& options = {});

}  // namespace partsynth

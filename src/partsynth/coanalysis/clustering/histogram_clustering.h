#pragma once
/// Segment clustering, first option of thesis §4.2.3 (after Sidi et al. 2011, Meng et al. 2013,
/// without their optimization step — see refinement/ for that): area-weighted feature histograms
/// per segment, Bhattacharyya distances (eq. 4.1), combined weighted distance (eq. 4.2),
/// Gaussian affinity — by default with local scaling (Zelnik-Manor & Perona 2004) instead of the
/// single σ of eq. 4.3, see HistogramClusteringOptions::affinity_neighbors — on the sparse graph
/// of each segment's nearest neighbours (neighbor_graph.h), normalized cuts (§2.4) with labels
/// that must be supported by a share of the shapes (supported_clusters.h).
///
/// Cost: near-linear in the number of segments n — histograms O(faces), the neighbour search
/// O(n log n · candidates), the affinity O(n · neighbors), a sparse eigen-solve O(nnz) per Lanczos
/// iteration, k-means O(n · k) per iteration; past LandmarkOptions::max_shapes shapes these run
/// on the landmark shapes' segments only and the rest are labeled by a k-d tree vote,
/// O(n log n). Nothing is n × n.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/clustering/clustering_algorithm.h"
#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/clustering/feature_bins.h"
#include "partsynth/coanalysis/clustering/histogram_metric.h"
#include "partsynth/coanalysis/clustering/landmark_segments.h"
#include "partsynth/coanalysis/clustering/neighbor_graph.h"
#include "partsynth/coanalysis/clustering/normalized_cuts.h"
#include "partsynth/coanalysis/clustering/segment_histograms.h"
#include "partsynth/coanalysis/clustering/supported_clusters.h"

namespace partsynth {

struct HistogramClusteringOptions {
  FeatureBinningOptions binning;  ///< 16 bins per continuous feature, 1% clipped at each end
  NormalizedCutsOptions ncuts;
  /// k of the local-scaling affinity (local_scaling_affinity: σ_i = distance to the k-th
  /// nearest segment); 0 = the thesis's global-σ affinity of eq. 4.3 (gaussian_affinity).
  /// 7 is Zelnik-Manor & Perona's choice; on the COSEG chairs it lifts accuracy without
  /// refinement 0.836 → 0.886 and with refinement 0.884 → 0.890 (docs/BENCHMARKS.md).
  int affinity_neighbors = 7;
  NeighborSearchOptions search;  ///< the sparse neighbour graph of the affinity
  SupportOptions support;        ///< minimum support of a label, small segments
  LandmarkOptions landmarks;     ///< large collections: the spectral step on landmark shapes
};

/// Everything the histogram option computes before the affinity (reused by `structural`).
struct SegmentDistances {
  std::vector<Eigen::VectorXd> areas;       ///< per shape: face areas
  std::vector<CollectionSegment> segments;  ///< the collection's non-empty segments
  FeatureBinning binning;
  SegmentHistograms histograms;  ///< per feature: segments × bins
  HistogramMetric metric;        ///< eq. 4.2 for any pair of segments
};

/// Validate a ClusteringInput for a feature-based algorithm and compute eq. 4.1–4.2.
/// @throws UsageError for no feature columns or all weights zero ("shapes with no features"
///         cannot be clustered by histograms: use `passthrough`); PreconditionError for
///         missing shapes/segments/features or mismatched counts.
SegmentDistances compute_segment_distances(const ClusteringInput& input,
                                           const HistogramClusteringOptions& options);

/// The label of every segment from the spectral clustering of landmark subset `subset` of
/// options.landmarks.subsets (landmark_shapes; every segment when the collection has at most
/// options.landmarks.max_shapes shapes): the neighbour graph (nearest_neighbors over
/// `embedding`), its affinity (local scaling, or eq. 4.3 with affinity_neighbors = 0), the
/// spectral embedding (normalized_cuts.h; k from the eigengap with input.auto_clusters) and
/// supported_clusters on its rows; the other segments take their nearest landmarks' vote.
Eigen::VectorXi landmark_subset_labels(const ClusteringInput& input, const SegmentDistances& sd,
                                       const Eigen::MatrixXd& embedding,
                                       const NodeDistance& distance,
                                       const HistogramClusteringOptions& options, int subset);

/// Per-face labels from the segment distance `distance` (shared by both spectral options),
/// after validating k: landmark_subset_labels of subset 0, or — above
/// options.landmarks.max_shapes shapes with options.landmarks.subsets > 1 — of every subset,
/// keeping the labeling the others agree with most (most_agreeing_labeling, each segment
/// weighted by its share of its shape's area, so that every shape counts equally).
std::vector<std::vector<int>> cluster_segments(const ClusteringInput& input,
                                               const SegmentDistances& sd,
                                               const Eigen::MatrixXd& embedding,
                                               const NodeDistance& distance,
                                               const HistogramClusteringOptions& options);

/// The `histogram` clustering algorithm. @throws PreconditionError when
/// options.affinity_neighbors < 0 or options.landmarks.subsets < 1.
std::unique_ptr<ClusteringAlgorithm> make_histogram_clustering(
    const HistogramClusteringOptions& options = {});

}  // namespace partsynth

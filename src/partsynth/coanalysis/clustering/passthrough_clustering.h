#pragma once
/// Segment clustering, third option of thesis §4.2.3: "simply accepts the segmentation obtained
/// from the previous step as-is" (label = segment id). Needs no features.
#include <memory>

#include "partsynth/coanalysis/clustering/clustering_algorithm.h"

namespace partsynth {

/// The `passthrough` algorithm: per shape the segment ids renumbered 0.. in ascending id order
/// over the whole collection (ids that no face uses are dropped, so labels are dense).
/// n_clusters and auto_clusters are ignored. @throws PreconditionError on missing or mismatched
/// input.
std::unique_ptr<ClusteringAlgorithm> make_passthrough_clustering();

}  // namespace partsynth

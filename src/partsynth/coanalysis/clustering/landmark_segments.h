#pragma once
/// Segment clustering of large collections on landmark shapes (a landmark spectral clustering
/// in the sense of Chen & Cai 2011, applied to thesis §4.2.3). Above `max_shapes` shapes the
/// spectral step (neighbour graph, sparse eigen-solve, supported k-means) runs on the segments of
/// `max_shapes` landmark shapes taken evenly across the collection, and every other segment takes
/// the label its nearest landmark segments vote for. The spectral step's cost is then bounded
/// whatever the collection's size (10,000 sample chairs: clustering 47 s → 15 s on the loaded
/// 2-core machine), the vote is O(n log n) in the segments, and in a collection of many thousands
/// of shapes of one family a segment's 30 graph neighbours still span the part's variety instead
/// of being 30 of its hundreds of near-copies. The spectral clustering of one landmark subset
/// can land in a solution the collection does not support; several disjoint subsets are
/// clustered and the labeling they agree on is kept (LandmarkOptions::subsets).
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/clustering/neighbor_graph.h"

namespace partsynth {

struct LandmarkOptions {
  /// Collections of up to this many shapes are clustered whole; larger ones on this many
  /// landmark shapes (0 = always whole). 1,000 shapes give 8,000 segments at the default 8.
  int max_shapes = 1000;
  int voters = 7;  ///< nearest landmark segments voting for a segment's label
  /// Disjoint landmark subsets clustered in turn (subset t starts t / subsets of the way into
  /// the first stride); the collection keeps the labeling the others agree with most
  /// (most_agreeing_labeling, labeling_agreement.h). 1 = the first subset only. Which 1,000
  /// shapes are clustered can decide the result: of 10,000 sample chairs, every 10th shape
  /// labels the collection 58.5 % right before refinement, the subsets starting at shape 3
  /// and 6 91.7 % and 89.6 % (docs/BENCHMARKS.md, issue 14). 3 is the fewest subsets in
  /// which one that disagrees is outvoted; the cost is three spectral steps instead of one,
  /// only above max_shapes shapes.
  int subsets = 3;
};

/// The landmark shapes of a collection of `num_shapes`: floor((j · subsets + subset) ·
/// num_shapes / (max_shapes · subsets)) for j = 0..max_shapes−1 — subset 0 is
/// floor(j · num_shapes / max_shapes) whatever `subsets` —, or every shape when num_shapes <=
/// max_shapes (or max_shapes <= 0). Subsets 0..subsets−1 are disjoint when num_shapes >=
/// max_shapes · subsets.
/// @throws PreconditionError unless 0 <= subset < subsets.
std::vector<int> landmark_shapes(int num_shapes, int max_shapes, int subset = 0, int subsets = 1);

/// The label of every node from the labels of the `landmarks` (node ids, ascending): a landmark
/// keeps its own; any other node takes the label with the largest sum of weights
/// exp(−(d / d_v)²) over its `voters` nearest landmarks under `distance` (d_v: the distance to
/// the farthest of them; ties to the smaller label). Candidates come from a k-d tree over the
/// PCA-reduced `embedding` as in nearest_neighbors (search.candidates per node).
/// @param embedding  one row per node; @param landmark_labels  one label >= 0 per landmark
/// @throws PreconditionError when there are no landmarks, sizes differ or voters < 1.
Eigen::VectorXi vote_from_landmarks(const Eigen::MatrixXd& embedding, const NodeDistance& distance,
                                    const std::vector<int>& landmarks,
                                    const Eigen::VectorXi& landmark_labels, int voters,
                                    const NeighborSearchOptions& search = {});

}  // namespace partsynth

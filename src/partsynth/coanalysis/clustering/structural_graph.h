#pragma once
/// The hierarchical structural graph of one shape used by the `structural` clustering option
/// (thesis §4.2.3 second option, after Laga, Mortara, Spagnuolo 2013).
///
/// Level 0: one node per segment. Same-level edges: adjacency (the segments share a mesh edge)
/// and symmetry (see find_symmetric_segments). Level 1: one group node per set of segments
/// connected by symmetry edges (≥ 2 members, e.g. the four legs of a chair), with an enclosure
/// edge to each member. Simplification against Laga et al.: a single upper level (no recursive
/// grouping of adjacent groups), and symmetry by reflection of centroids only.
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/shape.h"

namespace partsynth {

struct StructuralGraphOptions {
  double min_area_ratio = 0.7;       ///< symmetric segments: smaller/larger area at least this
  double position_tolerance = 0.08;  ///< reflected centroid within this fraction of the diagonal
  /// symmetric segments: histogram distance (eq. 4.2) at most this fraction of the median
  /// distance between the shape's segments
  double max_distance_fraction = 0.6;
};

struct StructuralGraph {
  int num_segments = 0;                     ///< level-0 nodes (local indices)
  std::vector<std::vector<int>> adjacent;   ///< per segment: adjacent segments
  std::vector<std::vector<int>> symmetric;  ///< per segment: symmetric segments
  std::vector<std::vector<int>> groups;     ///< level-1 nodes: member segments
  std::vector<int> group_of;                ///< per segment: its group or -1
};

/// Build the graph of one shape.
/// @param segments   per face: local segment index 0..num_segments-1
/// @param seg_areas  per local segment: area
/// @param distances  num_segments × num_segments histogram distances (eq. 4.2)
StructuralGraph build_structural_graph(const Shape& shape, const std::vector<int>& segments,
                                       int num_segments, const Eigen::VectorXd& seg_areas,
                                       const Eigen::MatrixXd& distances,
                                       const StructuralGraphOptions& options = {});

}  // namespace partsynth

#pragma once
/// Shared steps of the segmentation algorithms: argument checks, how many segments each
/// connected component gets, and the post-processing that turns a face clustering into exactly
/// n connected segments (thesis §4.2.2: segments are regions of connected faces).
#include <string>
#include <vector>

#include "partsynth/coanalysis/segmentation/affinity_graph.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// Throws "ALGO: shape NAME: …": UsageError when n_segments > #F (the user asked for more
/// segments than the mesh has faces), PreconditionError when n_segments < 1 or the mesh has no
/// faces (the callers check both first).
void check_segment_request(const std::string& algorithm, const Shape& shape, int n_segments);

/// Segments per connected component of `g` for a requested total n: every component gets one,
/// the remaining max(0, n − #components) are shared in proportion to component area (largest
/// remainder; by face count when all areas are 0), never more than a component's face count.
/// The total is max(n, #components) (each component is at least one segment).
std::vector<int> segments_per_component(const AffinityGraph& g, int n_segments);

/// The same allocation over any pieces given their areas and face counts (same length): one
/// segment each, the remaining max(0, n − #pieces) by largest remainder on n·area/total − k,
/// capped at the face count; by face count when every area is 0.
std::vector<int> allocate_segments(std::vector<double> area, const std::vector<int>& faces,
                                   int n_segments);

/// Renumber labels to 0..k-1 in order of first face; returns k.
int compact_labels(std::vector<int>& labels);

/// Split every segment into its connected pieces in g (one new id per piece); returns the count.
int split_disconnected(const AffinityGraph& g, std::vector<int>& labels);

/// Post-processing to `target` connected segments:
///  1. split disconnected segments into connected pieces;
///  2. merge every piece smaller than `min_area_fraction` of its component's area, then, while
///     more than `target` remain, the smallest piece, into the neighbour it shares the largest
///     affinity (cut weight) with (pieces without neighbours — whole components — stay);
///  3. while fewer than `target` remain, split the largest-area segment of 2+ faces along its
///     Fiedler vector (fiedler_bisection), then repeat 1–2 (at most 4·target rounds).
/// Result ids are 0..k-1; k == target unless the components force more (k = #components) or a
/// mesh with fewer splittable faces forces fewer.
void enforce_segment_count(const AffinityGraph& g, std::vector<int>& labels, int target,
                           double min_area_fraction = 0.0);

/// Merge step alone (2. above, with target as the upper bound).
void merge_small_segments(const AffinityGraph& g, std::vector<int>& labels, int target,
                          double min_area_fraction);

}  // namespace partsynth

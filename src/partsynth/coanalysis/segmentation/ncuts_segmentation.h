#pragma once
/// 3D-NCuts individual segmentation (thesis §4.2.2 first option, after Tierny et al. [TLGG14]
/// and Shi & Malik 2000), and its recursive 2-way variant (second option).
#include <memory>

#include "partsynth/coanalysis/segmentation/affinity_graph.h"
#include "partsynth/coanalysis/segmentation/segmentation_algorithm.h"
#include "partsynth/geometry/kmeans.h"

namespace partsynth {

struct NCutsOptions {
  AffinityOptions affinity;  ///< dual-graph weights (concave creases cut cheaply)
  KMeansOptions kmeans{.max_iterations = 100, .restarts = 4, .seed = 1};
  /// Post-processing: pieces below this fraction of their component's area are merged into a
  /// neighbour before the count is fixed (see enforce_segment_count).
  double min_area_fraction = 0.002;
};

/// "ncuts": per connected component of the affinity graph (segments_per_component), the k
/// eigenvectors of L_sym with the smallest eigenvalues (Spectra shift-invert), rows normalized
/// to unit length (Ng, Jordan & Weiss 2002; thesis §2.4), k-means into k clusters; then
/// enforce_segment_count: clusters split into connected segments, tiny and surplus pieces
/// merged into their most strongly connected neighbour, missing segments made by Fiedler
/// bisection of the largest. Result: max(n, #components) connected segments.
std::unique_ptr<SegmentationAlgorithm> make_ncuts_segmentation(const NCutsOptions& options = {});

/// The ncuts segmentation of an affinity graph (the algorithm's body, for variants).
std::vector<int> ncuts_segment_graph(const AffinityGraph& g, int n_segments,
                                     const NCutsOptions& options = {});

/// "ncuts-recursive": start with one segment per component; repeatedly bisect (Fiedler vector,
/// best Ncut threshold) the segment whose split lowers the k-way cost Σ cut(S)/vol(S) (eq. 2.26
/// over the whole graph) the most, until n segments; then the same post-processing as ncuts.
std::unique_ptr<SegmentationAlgorithm> make_ncuts_recursive_segmentation(
    const NCutsOptions& options = {});

}  // namespace partsynth

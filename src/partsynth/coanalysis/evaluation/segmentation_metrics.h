#pragma once
/// The Princeton Segmentation Benchmark measures (Chen, Golovinskiy & Funkhouser, "A Benchmark
/// for 3D Mesh Segmentation", SIGGRAPH 2009), comparing one per-face segmentation of a mesh with
/// another, and their average over all human segmentations of the mesh.
///
/// Weighting follows the benchmark's own evaluation code (segEval, EvaluationMethods.h):
///  - Rand Index and the Consistency Errors count faces (every face weighs 1);
///  - the Hamming distance weighs faces by area (when the total area is 0: by count);
///  - the Cut Discrepancy measures distances along mesh edges (Dijkstra from the vertices on
///    the cuts, an approximation of geodesic distance) normalized by the mean distance of the
///    vertices from their centroid.
/// All values are errors: 0 for identical segmentations, larger is worse.
#include <vector>

#include "partsynth/core/mesh.h"

namespace partsynth {

struct SegmentationScores {
  /// 1 − Rand Index: the fraction of face pairs on which the two disagree (same segment in one,
  /// different segments in the other): (Σ C(a_i,2) + Σ C(b_j,2) − 2 Σ C(n_ij,2)) / C(#F,2).
  double rand_index = 0;
  /// Hamming distance (Huang & Dom 1995), area-weighted: Rm = missing rate = Σ over segments
  /// of b of the area not in their best-overlapping segment of a, over the total area; Rf =
  /// false alarm rate, the same with a and b swapped; hamming = (Rm + Rf) / 2.
  double hamming = 0, hamming_rm = 0, hamming_rf = 0;
  /// Cut Discrepancy: mean over the cut vertices of both segmentations of the edge-path
  /// distance to the nearest cut vertex of the other, over the mean vertex radius. Defined
  /// only when both have cuts or neither has (then 0); see cut_discrepancy_defined.
  double cut_discrepancy = 0;
  bool cut_discrepancy_defined = true;
  /// Global / Local Consistency Error (Martin et al. 2001), by face count:
  /// E(a,b,f) = |A(f) \ B(f)| / |A(f)|; GCE = min(Σ E(a,b,f), Σ E(b,a,f)) / #F,
  /// LCE = Σ min(E(a,b,f), E(b,a,f)) / #F.
  double gce = 0, lce = 0;
};

/// Compare segmentation `a` (e.g. an algorithm's, the benchmark's S1) with `b` (e.g. a human
/// one, S2) on `mesh`. Segment ids are arbitrary ints (need not be 0..k-1).
/// @throws PreconditionError when a or b does not have #F entries or the mesh has no faces.
SegmentationScores compare_segmentations(const Mesh& mesh, const std::vector<int>& a,
                                         const std::vector<int>& b);

/// The mean of compare_segmentations(mesh, predicted, h) over every h in `humans` (the
/// benchmark's per-mesh score). The cut discrepancy is averaged over the pairs where it is
/// defined (cut_discrepancy_defined false when none is).
/// @throws PreconditionError when humans is empty or a segmentation has the wrong length.
SegmentationScores average_scores(const Mesh& mesh, const std::vector<int>& predicted,
                                  const std::vector<std::vector<int>>& humans);

/// Mean of several score sets (per category or overall), cut discrepancy over defined ones.
SegmentationScores mean_scores(const std::vector<SegmentationScores>& scores);

}  // namespace partsynth

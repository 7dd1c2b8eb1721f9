#pragma once
/// Settings of the shape-graph construction (thesis §4.3.1), with documented defaults.
#include <string>

namespace partsynth {

struct GraphOptions {
  /// Parts that neither share edges nor intersect but come closer than this fraction of the shape's
  /// bounding-box diagonal are adjacent too ("near gap"): real models often have small gaps.
  double gap_fraction = 0.01;
  /// Merge same-label parts whose OBB trees intersect (thesis §4.3.1).
  bool merge_intersecting_parts = true;
  /// Symmetry: mean distance between one part's transformed sample points and the other part's
  /// vertices, as a fraction of the shape diagonal, below which the parts are symmetric.
  double symmetry_tolerance = 0.02;
  /// Symmetry prefilter: relative difference of the sorted OBB half extents ("eigenvectors
  /// similar in length", thesis §4.3.1).
  double symmetry_extent_tolerance = 0.15;
  /// Points of a part sampled for the symmetry check.
  int symmetry_samples = 96;
  /// Detect symmetries at all.
  bool detect_symmetry = true;

  /// Bytes that identify these settings (part of the cache key of stored graphs).
  std::string cache_key() const;
};

}  // namespace partsynth

#pragma once
/// Settings of the shape-graph construction (thesis §4.3.1), with documented defaults.
#include <string>

#include <Eigen/Core>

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
  /// Symmetry prefilter: largest difference of the sorted OBB half extents of two parts, as a
  /// fraction of the larger part's largest half extent ("eigenvectors similar in length", thesis
  /// §4.3.1; find_symmetry.h says why relative to the part's size and why this loose).
  double symmetry_extent_tolerance = 0.25;
  /// The shapes' up direction (unit). Shapes stand upright, so the symmetries between their
  /// parts keep up: translations, reflections across planes that contain up and rotations about
  /// axes along up (a chair's legs under its mirror planes and quarter turns). A mirror that
  /// turns up sideways relates, say, an airplane's horizontal stabilizer to its vertical fin —
  /// alike in shape, not in role — and is not a symmetry edge. The parameterization sets this
  /// from its spatial features' up (AnalysisOptions::graph_options).
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  /// How far (degrees) a reflection plane or rotation axis may lean away from `up`; legs of
  /// unequal length put their centers at different heights, tilting the plane through them.
  double symmetry_up_tolerance_degrees = 15.0;
  /// Points of a part sampled for the symmetry check.
  int symmetry_samples = 96;
  /// Detect symmetries at all.
  bool detect_symmetry = true;

  /// Bytes that identify these settings (part of the cache key of stored graphs).
  std::string cache_key() const;
};

}  // namespace partsynth

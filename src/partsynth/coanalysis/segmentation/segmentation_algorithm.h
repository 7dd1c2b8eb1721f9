#pragma once
/// Individual segmentation (thesis §4.2.2, §5.2 ISegmentationAlgorithm): one shape at a time,
/// faces to segment ids. Algorithms are pluggable: make_segmentation_algorithm(name).
#include <memory>
#include <string>
#include <vector>

#include "partsynth/core/shape.h"

namespace partsynth {

class SegmentationAlgorithm {
 public:
  virtual ~SegmentationAlgorithm() = default;
  /// Short name used on the command line ("ncuts", "ncuts-recursive", "labels", …).
  virtual std::string name() const = 0;
  /// A segment id >= 0 for every face of `shape` (#F entries): 0..n-1, every id used at least
  /// once, except for "labels", whose ids are the shape's label indices + 1 (sparse, the same
  /// label the same id in every shape; label_segmentation.h). `n_segments` is the requested
  /// count; algorithms that derive segments from data ignore it.
  virtual std::vector<int> segment(const Shape& shape, int n_segments) const = 0;
  /// True when segment() reads only the mesh (V, F) — not labels or components — so a stored
  /// result stays valid when the shape is relabeled (segmentation_store.h keys it by the
  /// geometry hash then). Default false: keyed by the whole shape.
  virtual bool reads_geometry_only() const { return false; }
  /// Text that changes whenever the algorithm's results would for the same input and count (its
  /// version and fixed settings); part of a stored segmentation's key. Default empty.
  virtual std::string settings() const { return {}; }
};

}  // namespace partsynth

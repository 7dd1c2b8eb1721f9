#pragma once
/// The segments of a whole collection as one list (thesis §4.2.3: "n is the total number of
/// segments"), the index space of the affinity matrix of segment clustering.
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/shape.h"

namespace partsynth {

/// One non-empty segment of one shape.
struct CollectionSegment {
  int shape = 0;           ///< index into the collection's shapes
  int segment = 0;         ///< the segment id within that shape
  std::vector<int> faces;  ///< its faces, ascending
  double area = 0;         ///< total face area
};

/// Every non-empty segment of every shape, ordered by (shape, segment id). Segment ids that no
/// face uses are skipped (documented fallback for "empty segments").
/// @param segments  per shape: a segment id >= 0 per face (#F entries)
/// @param areas     per shape: face areas (#F)
/// @throws PreconditionError when the counts disagree with the shapes or an id is negative.
std::vector<CollectionSegment> collect_segments(const std::vector<Shape>& shapes,
                                                const std::vector<std::vector<int>>& segments,
                                                const std::vector<Eigen::VectorXd>& areas);

/// Face areas of every shape (geometry/mesh_measures.h face_areas), in shape order.
std::vector<Eigen::VectorXd> collection_face_areas(const std::vector<Shape>& shapes);

/// Per shape a label per face from a label per collection segment (faces of skipped segments
/// cannot exist, so every face gets one).
std::vector<std::vector<int>> labels_from_segments(const std::vector<Shape>& shapes,
                                                   const std::vector<CollectionSegment>& segs,
                                                   const Eigen::VectorXi& segment_labels);

}  // namespace partsynth

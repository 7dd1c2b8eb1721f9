#pragma once
/// Segmentations that come with the shape (thesis §4.2.2 options three to five): its imported
/// labels, as they are or split into connected regions, and its mesh components.
#include <memory>

#include "partsynth/coanalysis/segmentation/segmentation_algorithm.h"

namespace partsynth {

/// "labels": one segment per distinct Shape::labels value (import --labels), ids renumbered
/// 0..k-1 in order of first face; unlabeled faces (-1) together form one more segment. Ignores
/// n. @throws UsageError when no face is labeled.
std::unique_ptr<SegmentationAlgorithm> make_label_segmentation();

/// "labels-split": as "labels", then every segment split into its connected pieces (faces
/// sharing an edge within one Shape::components object). Ignores n.
std::unique_ptr<SegmentationAlgorithm> make_label_split_segmentation();

/// "components": one segment per Shape::components id (mesh object / group / connected mesh),
/// renumbered 0..k-1; when components is missing (not #F long) the edge-connected pieces of
/// the mesh. Ignores n.
std::unique_ptr<SegmentationAlgorithm> make_component_segmentation();

}  // namespace partsynth

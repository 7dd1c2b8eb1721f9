#pragma once
/// Segmentations that come with the shape (thesis §4.2.2 options three to five): its imported
/// labels, as they are or split into connected regions, and its mesh components.
#include <memory>

#include "partsynth/coanalysis/segmentation/segmentation_algorithm.h"

namespace partsynth {

/// The segment id of a face with label index `label` in the "labels" segmentation: label + 1,
/// and 0 for an unlabeled face (-1). The ids keep the labels' identity across the collection
/// (the same label is the same id in every shape), so clustering them with `passthrough`
/// returns the imported labeling (thesis §4.2.2–4.2.3: "import segmentation" + "pass-through").
int label_segment_id(int label);

/// "labels": one segment per distinct Shape::labels value, with id label_segment_id(label) —
/// not renumbered per shape, so the ids are sparse (a shape without label 0 has no id 1); the
/// unlabeled faces together form segment 0. Ignores n. @throws UsageError when no face is
/// labeled.
std::unique_ptr<SegmentationAlgorithm> make_label_segmentation();

/// "labels-split": as "labels", then every segment split into its connected pieces (faces
/// sharing an edge within one Shape::components object). Ignores n.
std::unique_ptr<SegmentationAlgorithm> make_label_split_segmentation();

/// "components": one segment per Shape::components id (mesh object / group / connected mesh),
/// renumbered 0..k-1; when components is missing (not #F long) the edge-connected pieces of
/// the mesh. Ignores n.
std::unique_ptr<SegmentationAlgorithm> make_component_segmentation();

}  // namespace partsynth

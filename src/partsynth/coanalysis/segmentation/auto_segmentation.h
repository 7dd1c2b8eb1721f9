#pragma once
/// "auto" individual segmentation (thesis §4.2.2, for collections as people have them): the
/// shape is segmented on its prepared working copy (prepare_shape: welded, degenerate and
/// duplicate faces set aside, tiny components absorbed), so that a polygon soup of thousands of
/// unwelded triangles segments like the solid it depicts. Where the shape is made of many
/// pieces, the pieces (group_pieces: components grouped by contact and proximity) are the
/// segments; where it has few, normalized cuts split the large ones (the thesis's 3D-NCuts).
#include <memory>

#include "partsynth/coanalysis/preparation/prepare_shape.h"
#include "partsynth/coanalysis/segmentation/ncuts_segmentation.h"

namespace partsynth {

struct AutoSegmentationOptions {
  PreparationOptions preparation;  ///< the same defaults as the features' working copy
  NCutsOptions ncuts;              ///< inside a piece that gets more than one segment
  /// More pieces than this are grouped by proximity (group_pieces). 32 = four times the
  /// default budget of 8: a chair of slats, tubes and cushions keeps its pieces, a soup of
  /// crumbs is grouped into regions the clustering can still label.
  int max_pieces = 32;
};

/// "auto": prepare_shape → pieces (group_pieces, at most max_pieces) → ncuts with the requested
/// count n over the pieces' hosts (each piece's largest component), one mesh component per piece:
/// n is a budget shared over the pieces by area (segments_per_component: each piece at least one
/// segment, so a shape of P pieces gets max(n, P) segments), a piece given k > 1 segments is cut
/// by normalized cuts. A piece's other faces (absorbed and grouped components) take the segment of
/// the nearest face of its host. Segments are mapped back to the stored faces (a set-aside face
/// takes its working face's segment) and numbered 0..m−1. On a clean mesh — nothing welded, set
/// aside, absorbed or grouped — the result is exactly ncuts's. Reads the geometry only.
std::unique_ptr<SegmentationAlgorithm> make_auto_segmentation(
    const AutoSegmentationOptions& options = {});

}  // namespace partsynth

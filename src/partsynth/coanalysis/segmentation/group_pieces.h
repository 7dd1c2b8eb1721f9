#pragma once
/// The pieces a many-component shape is segmented into (thesis §4.2.2 on repository models,
/// docs/PREPARATION.md): the parts of the prepared working copy — connected components with the
/// tiny ones absorbed into their nearest part — grouped further by contact and proximity while
/// there are more than a stated number, so that a polygon soup of thousands of crumbs becomes a
/// handful of regions instead of thousands of segments.
#include <vector>

#include "partsynth/coanalysis/preparation/prepare_shape.h"

namespace partsynth {

struct Pieces {
  std::vector<int> piece;    ///< per working face: its piece, 0..count−1
  std::vector<double> area;  ///< per piece: total face area
  std::vector<int> faces;    ///< per piece: face count
  int count = 0;
  int grouped = 0;  ///< parts merged into another by proximity (0 when ≤ max_pieces)
};

/// Pieces of `p` (prepare_shape's result): its parts, then, while more than `max_pieces` remain,
/// the piece of smallest area merged into the neighbouring piece it is closest to — neighbours
/// and gaps from the bridge edges (bridge_components: touching seams and the spanning forest of
/// the components), ties to the larger neighbour. The bridges join every component, so the
/// grouping always reaches max_pieces. Deterministic; O(P log P + B) for P parts, B bridges.
/// Precondition: max_pieces >= 1.
Pieces group_pieces(const PreparedShape& p, int max_pieces);

}  // namespace partsynth

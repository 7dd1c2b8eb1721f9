#pragma once
/// Giving a copied part another label, making it a proxy (thesis §4.4.2, Figure 4.8).
#include "partsynth/explore/session_parts.h"

namespace partsynth {

/// Change the label of copied part p (PartOrigin::copy) to `label`. Its edges are re-oriented to
/// label order and their features and parameters recomputed for the new relations; each new
/// relation's count must stay ≤ A_max and each old one's ≥ A_min.
/// @throws UsageError when p is not a copied part, the label is invalid, equals the label of a
///         part adjacent to p, or a count leaves the range.
PartEdit relabel_part(SessionShape& shape, const CollectionContext& ctx, int p, int label);

}  // namespace partsynth

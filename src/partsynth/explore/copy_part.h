#pragma once
/// Copying a part to a new place as a new adjacency (thesis §4.4.2, Figure 4.8).
#include <optional>

#include "partsynth/explore/session_parts.h"
#include "partsynth/explore/similarity.h"

namespace partsynth {

/// Copy part p, moved by `transform` (rigid plus uniform scale, applied to p's geometry), as a new
/// part p′ adjacent to part q (thesis §4.4.2). The contact of the new edge is approximated from
/// the crossings of p′'s OBB edges with q's OBB faces and vice versa (contact_from_obbs); fewer
/// than 3 crossings reject the placement. `label` gives the copy another label at once (a proxy
/// part, Figure 4.8; see also relabel_part). The new relation's edge count must stay ≤ A_max.
/// Faces of the copy keep the provenance of p's faces. Returns the new part and edge.
/// @throws UsageError for invalid parts, a transform that is not rigid plus scale, a copy with
///         q's label, fewer than 3 contact points or a count leaving the range.
PartEdit copy_part(SessionShape& shape, const CollectionContext& ctx, int p, int q,
                   const Similarity& transform, std::optional<int> label = std::nullopt);

/// Rigid-plus-scale transform about the center of part p's OBB: scale by `scale`, rotate by R,
/// then translate by `translation` (what a manipulator produces).
Similarity transform_about_part(const SessionShape& shape, int p,
                                const Eigen::Vector3d& translation,
                                const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity(),
                                double scale = 1.0);

}  // namespace partsynth

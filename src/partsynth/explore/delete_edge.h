#pragma once
/// Deleting adjacency edges and parts of a session shape (thesis §4.4.2: the number of edges of a
/// relation is a search parameter, so the user can add and remove edges).
#include "partsynth/explore/session_parts.h"

namespace partsynth {

/// Delete the selected adjacency edge (thesis §4.4.2), allowed only while the relation's edge count
/// stays within the collection's [A_min, A_max]. A part left without any adjacency edge is removed
/// with its faces (deleting the handle–body edge of a vase removes the handle); the edit is refused
/// when that would remove every part.
/// @throws UsageError for an invalid selection or a count leaving the range.
PartEdit delete_edge(SessionShape& shape, const CollectionContext& ctx,
                     const EdgeSelection& selection);

/// Delete part p with all its edges (each affected relation's count must stay ≥ A_min).
/// @throws UsageError for an invalid part, the last part, or a count leaving the range.
PartEdit delete_part(SessionShape& shape, const CollectionContext& ctx, int part);

}  // namespace partsynth

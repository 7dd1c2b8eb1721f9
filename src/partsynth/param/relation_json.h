#pragma once
/// JSON form of relations (database storage, `partsynth relations --json`, the viewer).
#include <nlohmann/json.hpp>

#include "partsynth/core/label_set.h"
#include "partsynth/param/relation.h"

namespace partsynth {

/// Everything of a relation: labels (indices, and names when `labels` is given), edge count,
/// mean, variances, kept mask, covariance, PC variances and directions, mode, coefficients,
/// projection, per-edge (shape, edge, p, q, x, y), ranges and A_min/A_max. Exact round trip.
nlohmann::json relation_to_json(const Relation& r, const LabelSet* labels = nullptr);
/// Inverse of relation_to_json. @throws StoreError on a malformed document.
Relation relation_from_json(const nlohmann::json& j);

}  // namespace partsynth

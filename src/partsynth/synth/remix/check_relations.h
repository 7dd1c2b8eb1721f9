#pragma once
/// Plausibility check "relations inside the collection": every adjacent pair of a remixed shape is
/// arranged as the collection arranges that label pair. Each edge's four spatial features
/// x = (d_y, d_xz, θ, s) (thesis §4.3.2, eq. 4.4–4.5) are compared with the relation's
/// distribution by the Mahalanobis distance under its covariance (thesis §4.3.3): the distance
/// under all principal components of the relation's PCA, so it covers the relative scale s that
/// the one or two exploration parameters may not (a stretched leg is far in s even when its
/// parameters are ordinary).
#include <Eigen/Core>

#include "partsynth/explore/collection_context.h"
#include "partsynth/explore/session_shape.h"
#include "partsynth/synth/remix/check_result.h"

namespace partsynth {

/// The variance added to every feature before inverting a relation's covariance, so that a
/// feature that never varies in the collection (or a relation of 2–3 edges, whose covariance is
/// singular) may still vary by about its square root, 0.01 (features are relative lengths and
/// bounded scales of order 0.1–1, and angles in radians).
inline constexpr double k_mahalanobis_floor = 1e-4;

/// sqrt((x − x̄)ᵀ (Σ + floor·I)⁻¹ (x − x̄)) with the relation's mean x̄ and covariance Σ.
double relation_mahalanobis(const Relation& relation, const Eigen::Vector4d& x,
                            double floor = k_mahalanobis_floor);

/// "relations": value = the largest relation_mahalanobis over the shape's adjacency edges that
/// belong to a relation of the collection (features from the geometry: base_features); passes
/// when <= max_distance. An edge whose label pair never occurs in the collection fails (value
/// +inf). detail: per edge {"parts", "relation", "distance", "features"}.
CheckResult check_relations(const SessionShape& shape, const CollectionContext& ctx,
                            double max_distance);

}  // namespace partsynth

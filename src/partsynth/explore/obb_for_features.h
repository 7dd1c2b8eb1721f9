#pragma once
/// The OBB of a part moved so that its spatial features take given values (thesis §4.4.1,
/// eq. 4.8–4.9: translation, rotation and scale of the OBB of p for altered features).
#include <Eigen/Core>

#include "partsynth/explore/similarity.h"
#include "partsynth/geometry/obb.h"
#include "partsynth/graph/spatial_features.h"

namespace partsynth {

/// A box moved by the visualisation of an altered feature vector.
struct FeatureMove {
  Obb obb;               ///< the moved box
  Similarity transform;  ///< maps the base box onto `obb` (rigid plus uniform scale)
  Eigen::Vector4d features = Eigen::Vector4d::Zero();  ///< spatial_features of the moved pair
  bool rotation_skipped = false;  ///< Δθ ≠ 0 but u_q ∥ u_p: no rotation axis (thesis §4.4.1)
  bool horizontal_fallback = false;  ///< d_xz of the base pair was 0: direction chosen (see below)
  bool converged = true;             ///< the distance solve met its tolerance
};

/// Move `moving` relative to `anchor` so that the features of the pair equal `target`
/// (thesis §4.4.1). The pair is (p, q) = (moving, anchor) when `moving_is_p`, else
/// (anchor, moving); features are always those of (p, q) with p first in label order
/// (graph/spatial_features.h), so selecting the edge the other way round moves q relative to p.
///
/// Steps, each changing only the features it is meant to change:
/// 1. Scale (eq. 4.9): s′ = target[3] gives s′_r(p, q) by relative_scale_from_bounded; the moving
///    box is scaled about its center by s′_r/s_r (moving p) or s_r/s′_r (moving q).
/// 2. Rotation: u_p, u_q are the axes best aligned with the contact normal
///    (Obb::best_aligned_direction); the moving box turns by Δθ = target[2] − θ about
///    u_anchor × u_moving through `contact_center` (skipped when the axes are parallel, as in the
///    thesis). When the best-aligned axis of the turned box is not the turned axis (near-isotropic
///    boxes, THESIS-NOTES 7) the angle is corrected by a secant solve so θ hits its target.
/// 3. Translation (eq. 4.8): the center of the moving box is placed so that
///    d = c_p − c_q = D′ (target[0]·up + target[1]·h), h the horizontal direction of the base d.
///    The features are normalised by the merged-box diameter D′ of the moved pair, which depends on
///    the new position, so D′ is solved for (secant on D′ − merged_box_diameter). This replaces
///    eq. 4.8's Δd_y·d_y/|d_y| (which would move p the wrong way when d_y < 0: d_y is signed here)
///    by Δd_y·up, and makes the rotation's pivot irrelevant to the final center.
/// When the base d has no horizontal part, h is the horizontal part of the anchor's first OBB axis
/// not parallel to up (horizontal_fallback).
/// Targets outside the features' domain are brought into it: θ into [0, π/2], d_xz ≥ 0,
/// s into (−1, 1). Inside the domain the result reproduces `target` to about 1e-12.
/// @param moving, anchor  boxes with non-zero diameter (else the box is returned unchanged).
FeatureMove obb_for_features(const Obb& moving, const Obb& anchor, bool moving_is_p,
                             const Eigen::Vector3d& contact_normal,
                             const Eigen::Vector3d& contact_center, const Eigen::Vector4d& target,
                             const SpatialFeatureOptions& options = {});

/// Features of the pair with `moving` in its role (p when moving_is_p, else q).
Eigen::Vector4d pair_features(const Obb& moving, const Obb& anchor, bool moving_is_p,
                              const Eigen::Vector3d& contact_normal,
                              const SpatialFeatureOptions& options = {});

}  // namespace partsynth

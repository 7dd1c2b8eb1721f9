#pragma once
/// The transform that places a donor part on the contact of the part it replaces (thesis §4.5,
/// Figure 4.9).
#include <Eigen/Core>

#include "partsynth/explore/similarity.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// The alignment of a donor contact onto a target contact.
struct ContactAlignment {
  Similarity transform;          ///< donor coordinates → session coordinates (det < 0: mirrored)
  double scale = 1.0;            ///< target.diameter / donor.diameter
  bool mirrored = false;         ///< the donor part was mirrored across its contact plane
  double normal_rotation = 0.0;  ///< angle (rad) that turned the donor normal onto the target's
  double first_vector_rotation = 0.0;  ///< angle (rad) about the normal, |·| ≤ π/2
  bool scale_fallback = false;         ///< a contact diameter was 0: no scaling
  Eigen::Matrix3d target_frame =
      Eigen::Matrix3d::Identity();  ///< oriented (v1, v2, n) of the target
  Eigen::Matrix3d donor_frame = Eigen::Matrix3d::Identity();  ///< oriented (v1, v2, n) of the donor
};

/// Align contact `donor` (of the donor edge a*, its part centered at donor_part_center) onto
/// contact `target` (of the session edge a_pq, the replaced part centered at target_part_center),
/// thesis §4.5:
/// 1. scale by target.diameter / donor.diameter (1 when either is 0);
/// 2. orient each contact normal toward its part's OBB center; where it points away, all three
///    contact vectors are reversed ("we reverse the direction of the contact vectors");
/// 3. when the two frames (v1, v2, n) then differ in handedness ("the contact vectors disagree"),
///    mirror the donor part across its contact plane (the caller reverses its faces' winding);
/// 4. rotate the donor normal onto the target normal about their cross product;
/// 5. rotate about the target normal so the donor's first contact vector meets the target's first
///    contact vector or its inverse, whichever needs the smaller rotation;
/// 6. translate the donor contact center onto the target contact center.
/// The result maps the donor contact center exactly onto the target's and its oriented normal onto
/// the target's oriented normal. `forced_scale` > 0 replaces the scale of step 1.
ContactAlignment align_contacts(const Contact& target, const Eigen::Vector3d& target_part_center,
                                const Contact& donor, const Eigen::Vector3d& donor_part_center,
                                double forced_scale = 0.0);

}  // namespace partsynth

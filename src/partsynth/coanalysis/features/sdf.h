#pragma once
/// Shape Diameter Function (thesis §3.1.1; Shapira, Shamir & Cohen-Or 2008, "Consistent mesh
/// partitioning and skeletonisation using the shape diameter function" [SSCO08]).
///
/// Per face: rays from the centroid inside a cone around the inward normal (default 25 rays in
/// a 120° cone, CGAL's defaults), cast with Embree 3 (rtcIntersect1, faces in parallel with
/// TBB, one Embree device per process, one scene per call; tnear = 1e-7 of the bounding-box
/// diagonal, so the face itself is not hit). Only the first hit of a ray counts, and the ray is
/// dropped when that hit is "outside": the hit face's normal points against the ray
/// (n_hit · d <= 0), as §3.1.1 describes.
///
/// Ray weighting (§3.1.1: "the weights being the inverse of the angle between the ray and the
/// cone center because rays with a larger angle are more frequent"), by importance sampling:
/// over the cone's disk (radius R ∈ [0, 1], angle θ(R) = atan(tan(half angle)·R)) the
/// area-uniform ray density 2R weighted by 1/θ is P'(R) ∝ R / θ(R); ray i sits at
/// R_i = P⁻¹((i + ½)/n) on a golden-angle (Vogel) spiral and every ray counts once. The
/// expected value is that of 1/θ-weighted area-uniform rays, but all n rays carry equal
/// weight (explicit weights would leave the few central rays to dominate), and the outlier
/// rule below sees the weighted distribution. Then rays farther than 1.5 median absolute
/// deviations from the median length are rejected — SSCO08's "one standard deviation from the
/// median" with σ estimated robustly (1.4826·MAD = σ for normal data), the rule CGAL uses —
/// and the rest averaged (sdf_ray_mean). Pearson r against CGAL::sdf_values (both
/// postprocessed): 0.95–0.96 on COSEG chairs 9 and 13, ≥ 0.90 on 22 of the 23 COSEG chairs
/// (docs/BENCHMARKS.md).
/// The spiral's frame is fixed by the face's first edge, so the rays turn with the mesh.
/// Faces with no accepted ray (open meshes, zero-area faces, inside-out parts) take the mean of
/// their neighbours across edges, repeated outward from the faces that have a value; faces still
/// without one take the shape's median (0 when no face of the shape has a value).
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth {

struct SdfOptions {
  int rays = 25;              ///< rays per face (>= 1)
  double cone_degrees = 120;  ///< full opening angle of the cone, in (0, 180)
  /// Bilateral smoothing over face neighbourhoods (SSCO08 smooth the SDF; window and widths as
  /// CGAL's sdf_values postprocess), done by sdf_feature after the fallback.
  bool smooth = true;
};

/// The cone's ray directions in the cone's frame (axis +z), unit length, in spiral order: the
/// inverse-angle importance sampling above.
std::vector<Eigen::Vector3d> sdf_ray_directions(const SdfOptions& options);

/// One face's SDF from its accepted ray lengths (non-empty): the mean of the lengths within 1.5
/// median absolute deviations of the median (the median of an even count is the mean of the
/// middle two).
double sdf_ray_mean(const std::vector<double>& lengths);

/// Raw SDF in mesh units per face, before fallback and normalization; `hit` (optional) gets 1
/// for faces with at least one accepted ray, 0 otherwise (their value is 0).
/// Precondition: a valid mesh.
Eigen::VectorXd raw_shape_diameter(const Mesh& mesh, const SdfOptions& options,
                                   Eigen::VectorXi* hit = nullptr);

/// The "sdf" feature: raw_shape_diameter with the fallback above, bilaterally smoothed
/// (options.smooth), divided by its largest value (values in [0, 1], scale invariant; CGAL
/// normalizes linearly too). #F, finite.
Eigen::VectorXd sdf_feature(const Mesh& mesh, const SdfOptions& options);

}  // namespace partsynth

#pragma once
/// Shape Diameter Function (thesis §3.1.1; Shapira, Shamir & Cohen-Or 2008, "Consistent mesh
/// partitioning and skeletonisation using the shape diameter function" [SSCO08]).
///
/// Per face: rays from the centroid inside a cone around the inward normal (default 25 rays in
/// a 120° cone, CGAL's defaults; directions on a Vogel/golden-angle spiral over the cone's
/// disk, as CGAL samples them, the spiral's frame fixed by the face's first edge so the rays turn
/// with the mesh), cast with Embree 3 (rtcIntersect1, faces in parallel with TBB, one Embree
/// device per process, one scene per call;
/// tnear = 1e-7 of the bounding-box diagonal, so the face itself is not hit). Only the first hit
/// of a ray counts, and the ray is dropped when that hit is "outside": the hit face's normal
/// points against the ray (n_hit · d <= 0), as §3.1.1 describes. Each ray is weighted by the
/// inverse of its angle to the cone axis; rays farther than one standard deviation from the
/// median length are rejected (SSCO08), the rest averaged.
/// Faces with no accepted ray (open meshes, zero-area faces, inside-out parts) take the mean of
/// their neighbours across edges, repeated outward from the faces that have a value; faces still
/// without one take the shape's median (0 when no face of the shape has a value).
#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth {

struct SdfOptions {
  int rays = 25;               ///< rays per face (>= 1)
  double cone_degrees = 120;   ///< full opening angle of the cone, in (0, 180)
  /// Bilateral smoothing over face neighbourhoods (SSCO08 smooth the SDF; window and widths as
  /// CGAL's sdf_values postprocess), done by sdf_feature after the fallback.
  bool smooth = true;
  /// Ray weights: false = the inverse of the ray's angle to the cone axis (thesis §3.1.1,
  /// SSCO08); true = a Gaussian exp(−½(3R)²) of the ray's disk radius R ∈ [0, 1] (σ = a third
  /// of the radius, as CGAL documents its weighting), closer to CGAL::sdf_values: Pearson r 0.91
  /// instead of 0.885 on COSEG chair 13. (CGAL's code computes exp(−½(R/3)²) over a spiral
  /// biased to the centre, R = i/n; sampling exactly so was measured: r 0.911 too — the rest of
  /// the difference is the pattern's rotation per face and the intersection arithmetic.)
  bool gaussian_weights = false;
};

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

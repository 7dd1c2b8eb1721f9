#pragma once
/// Closed, outward-oriented triangle-mesh primitives for the sample generator.
///
/// Every function here returns one closed shell: each edge is shared by exactly two faces, the two
/// faces traverse it in opposite directions, no face is degenerate, and the signed volume is
/// positive (faces counter-clockwise seen from outside). All shells are built by `loft`, which
/// skins a sequence of equally sized point rings and closes both ends with a fan (or a pole).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <vector>

#include "partsynth/core/mesh.h"

namespace partsynth::sample {

/// A closed polygon of points (one cross-section of a loft), or a single point (a pole).
using Ring = std::vector<Eigen::Vector3d>;

/// Skin consecutive rings into one closed shell. All rings except the first and last must have the
/// same number (>= 3) of points; the first/last ring may instead be a single point (a pole). A
/// non-pole end ring is closed by a fan around its centroid, so end rings must be star-shaped about
/// their centroid. The result is re-oriented so that its signed volume is positive.
/// Throws PreconditionError on malformed input.
Mesh loft(const std::vector<Ring>& rings);

/// Signed volume (divergence theorem); positive for a closed, outward-oriented mesh.
double signed_volume(const Mesh& mesh);

/// Reverse the orientation of every face.
void flip_faces(Mesh& mesh);

/// `mesh` mapped by the affine transform `t`; face order is reversed when t mirrors (det < 0), so
/// outward shells stay outward.
Mesh transformed(const Mesh& mesh, const Eigen::Affine3d& t);

/// Move every vertex by `f` in place (the caller keeps `f` orientation-preserving and fold-free).
void deform(Mesh& mesh, const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& f);

/// Surface of revolution about the y axis. `profile` holds (radius, y) pairs from the first to the
/// last ring; a radius of 0 is allowed only at either end (a pole), elsewhere radii must be > 0.
/// Non-pole ends are closed by flat caps. `segments` points per ring (>= 3). The optional
/// `radial_scale(phi, ring)` multiplies the radius of ring `ring` at angle phi (e.g. a star base);
/// it must stay > 0.
Mesh lathe(const std::vector<Eigen::Vector2d>& profile, int segments,
           const std::function<double(double, int)>& radial_scale = nullptr);

/// Capped frustum (tapered cylinder) along +y from y = 0 (radius r_bottom) to y = height (r_top).
Mesh frustum(double r_bottom, double r_top, double height, int segments);

/// Box centred at the origin with half extents `half`, vertical edges rounded with
/// `corner_radius` (quarter circles of segments/4 steps) and the top (and, when `bevel_bottom`,
/// bottom) edges rounded with `bevel` (segments/8 steps). Radii are clamped to keep the shell valid
/// (corner_radius < min(hx, hz), bevel <= 0.8 corner_radius and <= 0.8 hy). The caps are subdivided
/// into concentric rings and the sides into `height_segments` bands so that the box can be bent.
Mesh rounded_box(const Eigen::Vector3d& half, double corner_radius, double bevel, int segments,
                 int height_segments = 1, bool bevel_bottom = true);

/// Superellipsoid centred at the origin with semi-axes `radii` (y is the polar axis), latitude
/// exponent `e_lat` and longitude exponent `e_lon` (1, 1 = ellipsoid; small = boxy).
Mesh superellipsoid(const Eigen::Vector3d& radii, double e_lat, double e_lon, int segments);

/// Ellipsoid centred at the origin with semi-axes `radii`.
Mesh ellipsoid(const Eigen::Vector3d& radii, int segments);

/// n + 1 points of the cubic Bézier curve p0 p1 p2 p3 (including both ends).
std::vector<Eigen::Vector3d> bezier(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                    const Eigen::Vector3d& p2, const Eigen::Vector3d& p3, int n);

/// n + 1 points of center + radius (cos a u + sin a v) for a from a0 to a1 (u, v orthonormal).
std::vector<Eigen::Vector3d> arc(const Eigen::Vector3d& center, const Eigen::Vector3d& u,
                                 const Eigen::Vector3d& v, double radius, double a0, double a1,
                                 int n);

/// Swept circular tube of constant `radius` along the polyline `path` (>= 2 distinct consecutive
/// points), with flat end caps. Cross-sections use rotation-minimising (parallel-transport) frames.
/// The path must not turn more sharply than its radius allows.
Mesh tube(const std::vector<Eigen::Vector3d>& path, double radius, int segments);

/// Torus arc: a tube of radius `minor` along the circle arc center + major (cos a u + sin a v),
/// a in [a0, a1] (|a1 - a0| < 2 pi), with flat end caps.
Mesh torus_arc(const Eigen::Vector3d& center, const Eigen::Vector3d& u, const Eigen::Vector3d& v,
               double major, double minor, double a0, double a1, int segments);

/// Closed loop of 2 * points points of a symmetric NACA 00xx airfoil with a closed trailing edge:
/// leading edge at `leading_edge`, chord along the unit `chord_dir`, thickness along the unit
/// `thickness_dir`, `thickness_ratio` = max thickness / chord. Stations are cosine-spaced. The loop
/// is convex, so it can end a loft.
Ring airfoil_ring(const Eigen::Vector3d& leading_edge, const Eigen::Vector3d& chord_dir,
                  const Eigen::Vector3d& thickness_dir, double chord, double thickness_ratio,
                  int points);

/// Half thickness of the unit-chord NACA 00xx airfoil (closed trailing edge) at chord fraction x.
double naca_half_thickness(double x, double thickness_ratio);

/// Concatenate shells into one mesh (indices offset; no welding).
Mesh concatenate(const std::vector<Mesh>& meshes);

}  // namespace partsynth::sample

#pragma once
/// Oriented bounding boxes by PCA (thesis §4.3.1).
#include <array>
#include <vector>

#include <Eigen/Core>

#include "partsynth/geometry/pca.h"

namespace partsynth {

/// An oriented bounding box: the points p = center + axes · l with |l_k| <= half_extents[k].
///
/// Near-isotropic parts (THESIS-NOTES 7): when two PCA eigenvalues are within ~15% the two
/// axes can turn freely in their plane and an angle read off one axis is an artefact. The box keeps
/// the PCA eigenvalues in `variances` so callers can detect this (axes_ambiguous) and use
/// best_aligned_direction(), which replaces a tied axis by the direction in the tied plane closest
/// to the query; ObbOptions::refine_tied_axes additionally turns tied axes to the minimum-area
/// rectangle of the points in that plane (so a near-square frame gets axes along its sides).
struct Obb {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< middle of the box (not the point mean)
  /// Orthonormal, right-handed columns ordered by variance descending (Pca3 sign convention).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< >= 0, along each axis
  /// Variance of the points along each axis (the PCA eigenvalues, descending). 0 when unknown
  /// (obb_in_frame, hand-made boxes): then all axes count as tied in axes_ambiguous and
  /// best_aligned_direction, so set them when building boxes by hand.
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();

  /// Length of the box diagonal, 2·|half_extents| (thesis §4.3.2 "OBB diameter").
  double diameter() const;
  /// Volume 8·h0·h1·h2.
  double volume() const;
  /// True when p lies in the box grown by `tol` (>= 0, length units) along every axis.
  bool contains(const Eigen::Vector3d& p, double tol = 0.0) const;
  /// The 8 corners; corner k has local coordinate s_i·half_extents[i] with s_i = +1 when bit i of
  /// k is set, else −1 (corner 0 = all minus, corner 7 = all plus).
  std::array<Eigen::Vector3d, 8> corners() const;
  /// Local coordinates axesᵀ·(p − center).
  Eigen::Vector3d to_local(const Eigen::Vector3d& p) const;
  /// World coordinates center + axes·local.
  Eigen::Vector3d to_world(const Eigen::Vector3d& local) const;
  /// Index of the axis with the largest half extent (lowest index on ties).
  int longest_axis() const;
  /// Index k maximising |axes.col(k) · dir| (thesis §4.3.2: "the OBB axis of each part that is
  /// best aligned with the contact normal"); lowest index on ties. dir need not be unit.
  /// @throws PreconditionError when dir is zero or not finite.
  int best_aligned_axis(const Eigen::Vector3d& dir) const;
  /// True when the variances of axes i and j are tied within rel_tol (see eigenvalues_tied).
  /// @throws PreconditionError when i or j is out of range or rel_tol < 0.
  bool axes_ambiguous(int i, int j, double rel_tol = 0.15) const;
  /// The best-aligned axis direction, robust to near-isotropic boxes (THESIS-NOTES 7):
  /// k = best_aligned_axis(dir); if no other axis is tied with k (axes_ambiguous(k, j, rel_tol)),
  /// returns axes.col(k); otherwise returns the unit projection of dir onto the span of k and the
  /// axes tied with it (dir itself, normalised, when all three are tied), i.e. the axis the box
  /// would have in that direction had PCA picked it. Sign: dot(result, dir) >= 0.
  /// @throws PreconditionError when dir is zero or not finite, or rel_tol < 0.
  Eigen::Vector3d best_aligned_direction(const Eigen::Vector3d& dir, double rel_tol = 0.15) const;
};

/// Options for building an OBB.
struct ObbOptions {
  /// User-declared so that ObbOptions is not an aggregate: a braced id list such as {3, 4} then
  /// always means the vertex_ids of obb_from_points, never an ObbOptions.
  ObbOptions() = default;
  /// Turn axes whose variances are tied (eigenvalues_tied with `tie_rel_tol`) to the minimum-area
  /// rectangle of the points projected onto their plane (rotating calipers on the 2D hull).
  /// Only pairs are refined; when all three variances are tied the PCA axes are kept. Off by
  /// default: the thesis uses plain PCA axes. When on, `variances` holds the variance along the
  /// refined axes (re-sorted descending).
  bool refine_tied_axes = false;
  double tie_rel_tol = 0.15;  ///< THESIS-NOTES 7
};

/// OBB of all rows of `points` by PCA (thesis §4.3.1): axes from pca3, extents from the min/max of
/// the points in that frame, center = middle of that range.
/// @param points  #N by 3, N >= 1, finite.
/// @throws PreconditionError on an empty or non-finite point set or a wrong column count.
Obb obb_from_points(const Eigen::MatrixXd& points, const ObbOptions& options = {});

/// OBB of the rows `vertex_ids` of V (thesis §4.3.1). Repeated ids weigh the PCA repeatedly.
/// @param V  #V by 3; @param vertex_ids  non-empty, each in [0, #V).
/// @throws PreconditionError on an empty id list, an id out of range, wrong shape, non-finite
/// points.
Obb obb_from_points(const Eigen::MatrixXd& V, const std::vector<int>& vertex_ids,
                    const ObbOptions& options = {});

/// OBB of the faces `face_ids` of (V, F): obb_from_points over the distinct vertices they use.
/// @param V  #V by 3; @param F  #F by 3; @param face_ids  non-empty, each in [0, #F).
/// @throws PreconditionError on an empty list, ids or vertex indices out of range, wrong shapes.
Obb obb_from_faces(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                   const std::vector<int>& face_ids, const ObbOptions& options = {});

/// Box with the given frame fitted to the rows `vertex_ids` of V: center and half extents from the
/// min/max of the local coordinates; `variances` left 0.
/// @param axes  orthonormal columns (not checked). @throws PreconditionError as obb_from_points.
Obb obb_in_frame(const Eigen::MatrixXd& V, const std::vector<int>& vertex_ids,
                 const Eigen::Matrix3d& axes);

}  // namespace partsynth

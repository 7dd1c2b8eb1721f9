#pragma once
/// The distance between two shapes that the remix's novelty and diversity checks use: the
/// symmetric mean closest-point (Chamfer) distance between deterministic surface samples, relative
/// to the larger bounding-box diagonal. 0 for the same surface; a shape that differs from another
/// only in one exchanged part is about that part's share of the surface times how far it moved.
#include <Eigen/Core>
#include <limits>
#include <memory>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/point_kd_tree.h"

namespace partsynth {

/// `count` points on the faces of `mesh`, uniform by area and deterministic: the i-th point lies on
/// the face where the cumulative area reaches (i + ½)/count of the total, at barycentric
/// coordinates from the R2 low-discrepancy sequence (Roberts 2018). The same faces in the same
/// order give the same points. Empty when the mesh has no area.
Eigen::MatrixXd surface_samples(const Mesh& mesh, int count);

/// A shape's samples with their k-d tree and its diagonal.
struct SampledShape {
  std::shared_ptr<const PointKdTree> tree;
  double diagonal = 0.0;
};

/// surface_samples(mesh, count) in a k-d tree, with the mesh's bounding-box diagonal.
SampledShape sample_shape(const Mesh& mesh, int count);

/// (mean over a of min over b |a − b| + mean over b of min over a |b − a|) / 2, divided by the
/// larger diagonal. +inf when either has no samples. With `stop_at`, the sums stop as soon as they
/// reach it (they only grow): the result is then exact when below stop_at and some value
/// >= stop_at otherwise — what a nearest-shape search needs.
double shape_distance(const SampledShape& a, const SampledShape& b,
                      double stop_at = std::numeric_limits<double>::infinity());

}  // namespace partsynth

#pragma once
/// Shape Context (thesis §3.1.1, §5.2; Belongie, Malik & Puzicha 2002 in 2D, Kortgen et al. 2003
/// in 3D; quantized as in Hu, Fan & Liu 2012): per face, a 2-D histogram of where the other
/// points of the shape lie, by geodesic distance and by the angle between the face normal and
/// the vector to the point.
///
/// Here the "other points" are the geodesic sample vertices of agd.h (farthest-point sampled,
/// each weighted by the area of its Voronoi cell, so the histogram approximates an
/// area-weighted one over the whole surface); the face-to-sample distance is the mean of the
/// face corners' graph distances, divided by the largest sample distance on the shape (scale
/// invariant), binned uniformly in [0, 1]; the angle is binned uniformly in [0, π]; each sample
/// is split bilinearly between the two nearest bin centers along each axis (soft binning: the
/// histogram changes continuously with the geometry). Histograms sum to 1. The collection-level
/// step clusters all faces' histograms with k-means and keeps the cluster index
/// (compute_features.h).
#include <Eigen/Core>

#include "partsynth/coanalysis/features/agd.h"
#include "partsynth/core/mesh.h"

namespace partsynth {

/// #F by distance_bins·angle_bins histograms, bin (i, j) at column i·angle_bins + j.
/// Faces with a zero normal use angle π/2. With no samples every row is 0.
Eigen::MatrixXf shape_context_histograms(const Mesh& mesh, const GeodesicSamples& samples,
                                         int distance_bins, int angle_bins);

/// Index of the nearest row of `centers` (k by bins) for every row of H (#F by bins). #F.
Eigen::VectorXi assign_shape_context(const Eigen::MatrixXf& H, const Eigen::MatrixXd& centers);

}  // namespace partsynth

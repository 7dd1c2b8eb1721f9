#pragma once
/// Area-weighted feature histograms of segments (thesis §4.2.3, first option, after Sidi et al.
/// 2011 / Meng et al. 2013): "for each segment, one histogram per feature is computed by adding
/// the surface area of each segment face to the histogram bin corresponding to its feature value".
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/clustering/collection_segments.h"
#include "partsynth/coanalysis/clustering/feature_bins.h"

namespace partsynth {

/// One matrix per feature column: row i = histogram of segment i, normalized to sum 1.
using SegmentHistograms = std::vector<Eigen::MatrixXd>;

/// Histograms of every segment for every column of `binning`.
/// A segment of zero total area is histogrammed by face counts instead (documented fallback).
/// @param features  per shape (same order as the segments' shape indices)
/// @param areas     per shape: face areas
SegmentHistograms segment_histograms(const std::vector<FaceFeatures>& features,
                                     const std::vector<Eigen::VectorXd>& areas,
                                     const std::vector<CollectionSegment>& segments,
                                     const FeatureBinning& binning);

/// The histogram of an arbitrary weighted face set of one shape (the building block above;
/// used by the structural graph for groups of segments). Row vectors, one per column.
std::vector<Eigen::RowVectorXd> face_set_histograms(const FaceFeatures& features,
                                                    const Eigen::VectorXd& weights,
                                                    const std::vector<int>& faces,
                                                    const FeatureBinning& binning);

}  // namespace partsynth

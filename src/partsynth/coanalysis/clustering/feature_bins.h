#pragma once
/// Fixed histogram bins per feature column over a whole collection (thesis §4.2.3: "nbins ...
/// the same for each histogram"), shared by the segment histograms of clustering and the
/// per-label feature model of refinement.
#include <vector>

#include "partsynth/coanalysis/features/face_features.h"

namespace partsynth {

struct FeatureBinningOptions {
  int bins = 16;  ///< bins of a continuous column (categorical columns: one bin per category)
  /// Fraction of the collection's values clipped at each end of a continuous column's range
  /// (robust against curvature spikes: the range is the [clip, 1-clip] quantile interval, values
  /// outside fall into the first/last bin).
  double clip_fraction = 0.01;
};

/// Per column the value range and bin count.
struct FeatureBinning {
  std::vector<double> lo, hi;   ///< range of each continuous column (unused for categorical)
  std::vector<int> bins;        ///< bins of each column
  std::vector<int> categories;  ///< 0 = continuous, k > 0 = categorical (FaceFeatures::categories)

  int num_columns() const { return static_cast<int>(bins.size()); }
  /// The bin of value v of column c (clamped into range; categorical: the rounded category).
  int bin(int c, double v) const;
};

/// The bins of every column over all faces of all shapes.
/// @throws PreconditionError when the shapes' feature columns differ (names, categories) or options
///         are out of range (bins < 1, clip_fraction outside [0, 0.5)).
FeatureBinning make_feature_binning(const std::vector<FaceFeatures>& features,
                                    const FeatureBinningOptions& options = {});

/// The column layout of a collection's features: checks every shape has the same names and
/// categories as the first and returns the first. @throws PreconditionError otherwise or
/// when empty.
const FaceFeatures& check_feature_columns(const std::vector<FaceFeatures>& features);

}  // namespace partsynth

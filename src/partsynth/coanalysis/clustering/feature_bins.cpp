// Tested by tests/coanalysis/clustering/refine_labels_test.cpp (the label model's bins).
#include "partsynth/coanalysis/clustering/feature_bins.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {

int FeatureBinning::bin(int c, double v) const {
  const int nb = bins[static_cast<size_t>(c)];
  if (categories[static_cast<size_t>(c)] > 0) {
    const long b = std::lround(v);
    return static_cast<int>(std::clamp<long>(b, 0, nb - 1));
  }
  const double l = lo[static_cast<size_t>(c)], h = hi[static_cast<size_t>(c)];
  if (!(h > l) || !std::isfinite(v)) return 0;
  const int b = static_cast<int>(std::floor((v - l) / (h - l) * nb));
  return std::clamp(b, 0, nb - 1);
}

const FaceFeatures& check_feature_columns(const std::vector<FaceFeatures>& features) {
  if (features.empty()) throw PreconditionError("features: no shapes");
  const FaceFeatures& first = features.front();
  if (first.categories.size() != first.names.size())
    throw PreconditionError("features: " + std::to_string(first.names.size()) +
                            " column names but " + std::to_string(first.categories.size()) +
                            " category counts");
  for (size_t s = 0; s < features.size(); ++s) {
    const FaceFeatures& f = features[s];
    if (f.names != first.names || f.categories != first.categories)
      throw PreconditionError("features: shape " + std::to_string(s) +
                              " has other feature columns than shape 0");
    if (f.values.cols() != static_cast<Eigen::Index>(f.names.size()))
      throw PreconditionError("features: shape " + std::to_string(s) + " has " +
                              std::to_string(f.values.cols()) + " value columns for " +
                              std::to_string(f.names.size()) + " names");
  }
  return first;
}

FeatureBinning make_feature_binning(const std::vector<FaceFeatures>& features,
                                    const FeatureBinningOptions& options) {
  if (options.bins < 1) throw PreconditionError("histogram bins must be >= 1");
  if (!(options.clip_fraction >= 0 && options.clip_fraction < 0.5))
    throw PreconditionError("histogram clip fraction must be in [0, 0.5)");
  const FaceFeatures& layout = check_feature_columns(features);
  const int nc = layout.num_features();
  FeatureBinning b;
  b.lo.assign(static_cast<size_t>(nc), 0.0);
  b.hi.assign(static_cast<size_t>(nc), 0.0);
  b.bins.assign(static_cast<size_t>(nc), options.bins);
  b.categories = layout.categories;
  size_t rows = 0;
  for (const FaceFeatures& f : features) rows += static_cast<size_t>(f.values.rows());
  std::vector<double> values;  // one column of the whole collection at a time
  for (int c = 0; c < nc; ++c) {
    if (layout.categories[static_cast<size_t>(c)] > 0) {
      b.bins[static_cast<size_t>(c)] = layout.categories[static_cast<size_t>(c)];
      continue;
    }
    values.clear();
    values.reserve(rows);
    for (const FaceFeatures& f : features)
      for (Eigen::Index i = 0; i < f.values.rows(); ++i)
        if (std::isfinite(f.values(i, c))) values.push_back(f.values(i, c));
    if (values.empty()) continue;
    const auto quantile = [&](double q) {
      const size_t k = std::min(values.size() - 1,
                                static_cast<size_t>(q * static_cast<double>(values.size() - 1)));
      std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
      return values[k];
    };
    double lo = quantile(options.clip_fraction), hi = quantile(1.0 - options.clip_fraction);
    if (!(hi > lo)) {  // (nearly) constant after clipping: fall back to the full range
      lo = *std::min_element(values.begin(), values.end());
      hi = *std::max_element(values.begin(), values.end());
    }
    b.lo[static_cast<size_t>(c)] = lo;
    b.hi[static_cast<size_t>(c)] = hi;
  }
  return b;
}

}  // namespace partsynth

// Tested by tests/coanalysis/clustering/histogram_clustering_test.cpp (through the histogram
// clustering).
#include "partsynth/coanalysis/clustering/segment_histograms.h"

#include "partsynth/core/error.h"

namespace partsynth {

std::vector<Eigen::RowVectorXd> face_set_histograms(const FaceFeatures& features,
                                                    const Eigen::VectorXd& weights,
                                                    const std::vector<int>& faces,
                                                    const FeatureBinning& binning) {
  const int nc = binning.num_columns();
  std::vector<Eigen::RowVectorXd> h(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c)
    h[static_cast<size_t>(c)] = Eigen::RowVectorXd::Zero(binning.bins[static_cast<size_t>(c)]);
  double total = 0;
  for (int f : faces) total += weights[f];
  const bool by_count = !(total > 0);  // zero-area face set: count faces instead
  for (int f : faces) {
    const double w = by_count ? 1.0 : weights[f];
    for (int c = 0; c < nc; ++c)
      h[static_cast<size_t>(c)][binning.bin(c, features.values(f, c))] += w;
  }
  for (auto& row : h) {
    const double s = row.sum();
    if (s > 0) row /= s;
  }
  return h;
}

SegmentHistograms segment_histograms(const std::vector<FaceFeatures>& features,
                                     const std::vector<Eigen::VectorXd>& areas,
                                     const std::vector<CollectionSegment>& segments,
                                     const FeatureBinning& binning) {
  const int nc = binning.num_columns();
  const auto n = static_cast<Eigen::Index>(segments.size());
  SegmentHistograms H(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c)
    H[static_cast<size_t>(c)] = Eigen::MatrixXd::Zero(n, binning.bins[static_cast<size_t>(c)]);
  for (Eigen::Index i = 0; i < n; ++i) {
    const CollectionSegment& seg = segments[static_cast<size_t>(i)];
    const auto s = static_cast<size_t>(seg.shape);
    if (s >= features.size() || features[s].num_faces() != static_cast<int>(areas[s].size()))
      throw PreconditionError(
          "segment histograms: shape " + std::to_string(s) + ": features have " +
          (s < features.size() ? std::to_string(features[s].num_faces()) : "no") + " rows for " +
          std::to_string(areas[s].size()) + " faces");
    const auto h = face_set_histograms(features[s], areas[s], seg.faces, binning);
    for (int c = 0; c < nc; ++c) H[static_cast<size_t>(c)].row(i) = h[static_cast<size_t>(c)];
  }
  return H;
}

}  // namespace partsynth

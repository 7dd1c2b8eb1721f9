#include "partsynth/coanalysis/clustering/histogram_clustering.h"

#include <algorithm>
#include <string>

#include "partsynth/coanalysis/clustering/bhattacharyya_distance.h"
#include "partsynth/coanalysis/clustering/gaussian_affinity.h"
#include "partsynth/core/error.h"

namespace partsynth {

SegmentDistances compute_segment_distances(const ClusteringInput& input,
                                           const HistogramClusteringOptions& options) {
  if (!input.shapes || !input.segments)
    throw UsageError("segment clustering: shapes and segmentations are required");
  const auto& shapes = *input.shapes;
  if (shapes.empty()) throw UsageError("segment clustering: the collection has no shapes");
  if (!input.features || input.features->size() != shapes.size())
    throw UsageError("segment clustering: features are required for every shape (got " +
                     std::to_string(input.features ? input.features->size() : 0) + " for " +
                     std::to_string(shapes.size()) + " shapes)");
  const FaceFeatures& layout = check_feature_columns(*input.features);
  if (layout.num_features() == 0)
    throw UsageError("segment clustering: the shapes have no feature columns (use --cluster passthrough)");
  for (size_t s = 0; s < shapes.size(); ++s)
    if ((*input.features)[s].num_faces() != shapes[s].num_faces())
      throw UsageError("segment clustering: shape " + shapes[s].name + ": features have " +
                       std::to_string((*input.features)[s].num_faces()) + " rows for " +
                       std::to_string(shapes[s].num_faces()) + " faces");
  if (!input.feature_weights.empty()) {
    if (static_cast<int>(input.feature_weights.size()) != layout.num_features())
      throw UsageError("segment clustering: " + std::to_string(input.feature_weights.size()) +
                       " feature weights for " + std::to_string(layout.num_features()) + " features");
    double total = 0;
    for (double w : input.feature_weights) total += w;
    if (!(total > 0)) throw UsageError("segment clustering: every feature weight is zero");
  }
  SegmentDistances sd;
  sd.areas = collection_face_areas(shapes);
  sd.segments = collect_segments(shapes, *input.segments, sd.areas);
  sd.binning = make_feature_binning(*input.features, options.binning);
  sd.histograms = segment_histograms(*input.features, sd.areas, sd.segments, sd.binning);
  sd.metric = HistogramMetric(sd.histograms, input.feature_weights);
  return sd;
}

std::vector<std::vector<int>> cluster_segments_spectral(const ClusteringInput& input,
                                                        const SegmentDistances& sd,
                                                        const Eigen::SparseMatrix<double>& affinity,
                                                        const HistogramClusteringOptions& options) {
  const int n = static_cast<int>(sd.segments.size());
  if (n == 0) throw UsageError("segment clustering: the collection has no faces");
  if (!input.auto_clusters && input.n_clusters < 1)
    throw UsageError("segment clustering: the number of clusters must be >= 1");
  if (!input.auto_clusters && input.n_clusters > n)
    throw UsageError("cannot make " + std::to_string(input.n_clusters) + " clusters from " +
                     std::to_string(n) + " segments (ask for fewer clusters or more segments)");
  const int kmax = options.ncuts.max_auto_clusters;
  const int count = input.auto_clusters ? std::min(n, kmax + 1) : input.n_clusters;
  const SpectralEmbedding e = laplacian_eigenvectors(affinity, count, options.ncuts);
  const int k = input.auto_clusters ? eigengap_clusters(e.eigenvalues, n, kmax) : input.n_clusters;
  std::vector<SupportNode> nodes(static_cast<size_t>(n));
  std::vector<double> shape_area(input.shapes->size(), 0.0);
  for (const CollectionSegment& seg : sd.segments) shape_area[static_cast<size_t>(seg.shape)] += seg.area;
  for (int i = 0; i < n; ++i) {
    const CollectionSegment& seg = sd.segments[static_cast<size_t>(i)];
    const double total = shape_area[static_cast<size_t>(seg.shape)];
    nodes[static_cast<size_t>(i)] = {seg.shape, total > 0 ? seg.area / total : 1.0};
  }
  const Eigen::VectorXi labels = supported_clusters(e.eigenvectors.leftCols(k), nodes,
                                                    static_cast<int>(input.shapes->size()), k,
                                                    options.support, options.ncuts.kmeans);
  return labels_from_segments(*input.shapes, sd.segments, labels);
}

namespace {

class HistogramClustering : public ClusteringAlgorithm {
 public:
  explicit HistogramClustering(HistogramClusteringOptions o) : options_(std::move(o)) {
    if (options_.affinity_neighbors < 0)
      throw UsageError("histogram clustering: affinity neighbors must be >= 0");
  }
  std::string name() const override { return "histogram"; }
  bool requires_features() const override { return true; }
  std::vector<std::vector<int>> cluster(const ClusteringInput& input) const override {
    const SegmentDistances sd = compute_segment_distances(input, options_);
    const NeighborGraph g = nearest_neighbors(
        sd.metric.embedding(), [&](int i, int j) { return sd.metric(i, j); }, options_.search);
    const Eigen::SparseMatrix<double> A = options_.affinity_neighbors > 0
                                              ? local_scaling_affinity(g, options_.affinity_neighbors)
                                              : gaussian_affinity(g);
    return cluster_segments_spectral(input, sd, A, options_);
  }

 private:
  HistogramClusteringOptions options_;
};

}  // namespace

std::unique_ptr<ClusteringAlgorithm> make_histogram_clustering(
    const HistogramClusteringOptions& options) {
  return std::make_unique<HistogramClustering>(options);
}

}  // namespace partsynth

#include "partsynth/coanalysis/clustering/histogram_clustering.h"

#include <algorithm>
#include <string>

#include "partsynth/coanalysis/clustering/gaussian_affinity.h"
#include "partsynth/coanalysis/clustering/labeling_agreement.h"
#include "partsynth/core/error.h"

namespace partsynth {

SegmentDistances compute_segment_distances(const ClusteringInput& input,
                                           const HistogramClusteringOptions& options) {
  if (!input.shapes || !input.segments)
    throw PreconditionError("segment clustering: shapes and segmentations are required");
  const auto& shapes = *input.shapes;
  if (shapes.empty()) throw PreconditionError("segment clustering: the collection has no shapes");
  if (!input.features || input.features->size() != shapes.size())
    throw PreconditionError("segment clustering: features are required for every shape (got " +
                            std::to_string(input.features ? input.features->size() : 0) + " for " +
                            std::to_string(shapes.size()) + " shapes)");
  const FaceFeatures& layout = check_feature_columns(*input.features);
  if (layout.num_features() == 0)
    throw UsageError(
        "segment clustering: the shapes have no feature columns (use --cluster passthrough)");
  for (size_t s = 0; s < shapes.size(); ++s)
    if ((*input.features)[s].num_faces() != shapes[s].num_faces())
      throw PreconditionError("segment clustering: shape " + shapes[s].name + ": features have " +
                              std::to_string((*input.features)[s].num_faces()) + " rows for " +
                              std::to_string(shapes[s].num_faces()) + " faces");
  if (!input.feature_weights.empty()) {
    if (static_cast<int>(input.feature_weights.size()) != layout.num_features())
      throw PreconditionError(
          "segment clustering: " + std::to_string(input.feature_weights.size()) +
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

Eigen::VectorXi landmark_subset_labels(const ClusteringInput& input, const SegmentDistances& sd,
                                       const Eigen::MatrixXd& embedding,
                                       const NodeDistance& distance,
                                       const HistogramClusteringOptions& options, int subset) {
  const int n = static_cast<int>(sd.segments.size());
  const int num_shapes = static_cast<int>(input.shapes->size());
  std::vector<double> shape_area(input.shapes->size(), 0.0);
  for (const CollectionSegment& seg : sd.segments)
    shape_area[static_cast<size_t>(seg.shape)] += seg.area;
  // The landmark segments (every segment when the collection is small enough), ascending.
  const std::vector<int> chosen =
      landmark_shapes(num_shapes, options.landmarks.max_shapes, subset, options.landmarks.subsets);
  std::vector<int> shape_slot(static_cast<size_t>(num_shapes), -1);
  for (size_t j = 0; j < chosen.size(); ++j)
    shape_slot[static_cast<size_t>(chosen[j])] = static_cast<int>(j);
  std::vector<int> nodes;
  for (int i = 0; i < n; ++i)
    if (shape_slot[static_cast<size_t>(sd.segments[static_cast<size_t>(i)].shape)] >= 0)
      nodes.push_back(i);
  const int m = static_cast<int>(nodes.size());
  const bool whole = m == n;
  if (!input.auto_clusters && input.n_clusters > m)
    throw UsageError("cannot make " + std::to_string(input.n_clusters) + " clusters from the " +
                     std::to_string(m) + " segments of the landmark shapes");
  Eigen::MatrixXd sub;
  if (!whole) {
    sub.resize(m, embedding.cols());
    for (int a = 0; a < m; ++a) sub.row(a) = embedding.row(nodes[static_cast<size_t>(a)]);
  }
  const NeighborGraph g = nearest_neighbors(
      whole ? embedding : sub,
      [&](int a, int b) {
        return distance(nodes[static_cast<size_t>(a)], nodes[static_cast<size_t>(b)]);
      },
      options.search);
  const Eigen::SparseMatrix<double> affinity =
      options.affinity_neighbors > 0 ? local_scaling_affinity(g, options.affinity_neighbors)
                                     : gaussian_affinity(g);
  const int kmax = options.ncuts.max_auto_clusters;
  const int count = input.auto_clusters ? std::min(m, kmax + 1) : input.n_clusters;
  const SpectralEmbedding e = laplacian_eigenvectors(affinity, count, options.ncuts);
  const int k = input.auto_clusters ? eigengap_clusters(e.eigenvalues, m, kmax) : input.n_clusters;
  std::vector<SupportNode> support_nodes(static_cast<size_t>(m));
  for (int a = 0; a < m; ++a) {
    const CollectionSegment& seg = sd.segments[static_cast<size_t>(nodes[static_cast<size_t>(a)])];
    const double total = shape_area[static_cast<size_t>(seg.shape)];
    support_nodes[static_cast<size_t>(a)] = {shape_slot[static_cast<size_t>(seg.shape)],
                                             total > 0 ? seg.area / total : 1.0};
  }
  const Eigen::VectorXi landmark_labels =
      supported_clusters(e.eigenvectors.leftCols(k), support_nodes, static_cast<int>(chosen.size()),
                         k, options.support, options.ncuts.kmeans);
  return whole ? landmark_labels
               : vote_from_landmarks(embedding, distance, nodes, landmark_labels,
                                     options.landmarks.voters, options.search);
}

std::vector<std::vector<int>> cluster_segments(const ClusteringInput& input,
                                               const SegmentDistances& sd,
                                               const Eigen::MatrixXd& embedding,
                                               const NodeDistance& distance,
                                               const HistogramClusteringOptions& options) {
  const int n = static_cast<int>(sd.segments.size());
  if (n == 0) throw PreconditionError("segment clustering: the collection has no faces");
  if (!input.auto_clusters && input.n_clusters < 1)
    throw PreconditionError("segment clustering: the number of clusters must be >= 1");
  if (!input.auto_clusters && input.n_clusters > n)
    throw UsageError("cannot make " + std::to_string(input.n_clusters) + " clusters from " +
                     std::to_string(n) + " segments (ask for fewer clusters or more segments)");
  const int num_shapes = static_cast<int>(input.shapes->size());
  std::vector<double> shape_area(input.shapes->size(), 0.0);
  for (const CollectionSegment& seg : sd.segments)
    shape_area[static_cast<size_t>(seg.shape)] += seg.area;
  const bool landmarked =
      options.landmarks.max_shapes > 0 && num_shapes > options.landmarks.max_shapes;
  const int subsets = landmarked ? std::max(1, options.landmarks.subsets) : 1;
  std::vector<Eigen::VectorXi> candidates;
  for (int t = 0; t < subsets; ++t)
    candidates.push_back(landmark_subset_labels(input, sd, embedding, distance, options, t));
  int chosen = 0;
  if (candidates.size() > 1) {
    // Each shape counts equally: a segment weighs its share of its shape's area.
    Eigen::VectorXd weights(n);
    for (int i = 0; i < n; ++i) {
      const CollectionSegment& seg = sd.segments[static_cast<size_t>(i)];
      const double total = shape_area[static_cast<size_t>(seg.shape)];
      weights[i] = total > 0 ? seg.area / total : 1.0;
    }
    chosen = most_agreeing_labeling(candidates, weights);
  }
  const Eigen::VectorXi& labels = candidates[static_cast<size_t>(chosen)];
  return labels_from_segments(*input.shapes, sd.segments, labels);
}

namespace {

class HistogramClustering : public ClusteringAlgorithm {
 public:
  explicit HistogramClustering(HistogramClusteringOptions o) : options_(std::move(o)) {
    if (options_.affinity_neighbors < 0)
      throw PreconditionError("histogram clustering: affinity neighbors must be >= 0");
    if (options_.landmarks.subsets < 1)
      throw PreconditionError("histogram clustering: landmark subsets must be >= 1");
  }
  std::string name() const override { return "histogram"; }
  bool requires_features() const override { return true; }
  std::vector<std::vector<int>> cluster(const ClusteringInput& input) const override {
    const SegmentDistances sd = compute_segment_distances(input, options_);
    return cluster_segments(
        input, sd, sd.metric.embedding(), [&](int i, int j) { return sd.metric(i, j); }, options_);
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

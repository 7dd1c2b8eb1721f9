#include "partsynth/coanalysis/clustering/structural_clustering.h"

#include <cmath>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

/// Area-weighted mean of the histograms of `members` (rows of H), per feature, into row `out`.
void mean_histogram(const SegmentHistograms& H, const std::vector<int>& members,
                    const std::vector<CollectionSegment>& segs, SegmentHistograms& dst, int out) {
  double total = 0;
  for (int m : members) total += segs[static_cast<size_t>(m)].area;
  for (size_t f = 0; f < H.size(); ++f) {
    Eigen::RowVectorXd h = Eigen::RowVectorXd::Zero(H[f].cols());
    for (int m : members)
      h += (total > 0 ? segs[static_cast<size_t>(m)].area / total
                      : 1.0 / static_cast<double>(members.size())) *
           H[f].row(m);
    dst[f].row(out) = h;
  }
}

}  // namespace

StructuralMetric::StructuralMetric(const HistogramMetric& own, HistogramMetric context,
                                   HistogramMetric group, Eigen::MatrixXd profile, double beta)
    : own_(&own),
      context_(std::move(context)),
      group_(std::move(group)),
      profile_(std::move(profile)),
      beta_(beta) {}

double StructuralMetric::operator()(int i, int j) const {
  if (i == j) return 0.0;
  const double de2 = (profile_.row(i) - profile_.row(j)).squaredNorm();
  const double dt2 = context_.squared(i, j) + group_.squared(i, j) + de2;
  return std::sqrt((1 - beta_) * own_->squared(i, j) + beta_ * dt2);
}

Eigen::MatrixXd StructuralMetric::embedding() const {
  const Eigen::MatrixXd a = own_->embedding(), b = context_.embedding(), c = group_.embedding();
  Eigen::MatrixXd X(a.rows(), a.cols() + b.cols() + c.cols() + profile_.cols());
  X << std::sqrt(1 - beta_) * a, std::sqrt(beta_) * b, std::sqrt(beta_) * c,
      std::sqrt(beta_) * profile_;
  return X;
}

StructuralMetric structural_metric(const ClusteringInput& input, const SegmentDistances& sd,
                                   const StructuralClusteringOptions& options) {
  if (!(options.structure_weight >= 0 && options.structure_weight <= 1))
    throw PreconditionError("structural clustering: structure weight must be in [0, 1]");
  const auto& shapes = *input.shapes;
  const int n = static_cast<int>(sd.segments.size());
  SegmentHistograms context = sd.histograms, group = sd.histograms;
  Eigen::MatrixXd profile = Eigen::MatrixXd::Zero(n, 3);
  int begin = 0;
  for (size_t s = 0; s < shapes.size(); ++s) {
    int end = begin;
    while (end < n && sd.segments[static_cast<size_t>(end)].shape == static_cast<int>(s)) ++end;
    const int local_n = end - begin;
    if (local_n == 0) continue;
    // Local segment index per face, local areas, the shape's block of the distance matrix.
    std::vector<int> local(static_cast<size_t>(shapes[s].num_faces()), 0);
    Eigen::VectorXd areas(local_n);
    for (int i = 0; i < local_n; ++i) {
      const CollectionSegment& seg = sd.segments[static_cast<size_t>(begin + i)];
      for (int f : seg.faces) local[static_cast<size_t>(f)] = i;
      areas[i] = seg.area;
    }
    const Eigen::MatrixXd block = sd.metric.block(begin, end);
    const StructuralGraph g =
        build_structural_graph(shapes[s], local, local_n, areas, block, options.graph);
    for (int i = 0; i < local_n; ++i) {
      const int gi = begin + i;
      std::vector<int> nbrs;
      for (int j : g.adjacent[static_cast<size_t>(i)]) nbrs.push_back(begin + j);
      if (!nbrs.empty()) mean_histogram(sd.histograms, nbrs, sd.segments, context, gi);
      const int grp = g.group_of[static_cast<size_t>(i)];
      double group_size = 1;
      if (grp >= 0) {
        std::vector<int> members;
        for (int j : g.groups[static_cast<size_t>(grp)]) members.push_back(begin + j);
        mean_histogram(sd.histograms, members, sd.segments, group, gi);
        group_size = static_cast<double>(members.size());
      }
      profile(gi, 0) = std::log1p(static_cast<double>(g.adjacent[static_cast<size_t>(i)].size()));
      profile(gi, 1) = std::log1p(static_cast<double>(g.symmetric[static_cast<size_t>(i)].size()));
      profile(gi, 2) = std::log1p(group_size);
    }
    begin = end;
  }
  return StructuralMetric(sd.metric, HistogramMetric(context, input.feature_weights),
                          HistogramMetric(group, input.feature_weights), std::move(profile),
                          options.structure_weight);
}

namespace {

class StructuralClustering : public ClusteringAlgorithm {
 public:
  explicit StructuralClustering(StructuralClusteringOptions o) : options_(std::move(o)) {}
  std::string name() const override { return "structural"; }
  bool requires_features() const override { return true; }
  std::vector<std::vector<int>> cluster(const ClusteringInput& input) const override {
    const SegmentDistances sd = compute_segment_distances(input, options_.histogram);
    const StructuralMetric metric = structural_metric(input, sd, options_);
    return cluster_segments(
        input, sd, metric.embedding(), [&](int i, int j) { return metric(i, j); },
        options_.histogram);
  }

 private:
  StructuralClusteringOptions options_;
};

}  // namespace

std::unique_ptr<ClusteringAlgorithm> make_structural_clustering(
    const StructuralClusteringOptions& options) {
  if (!(options.structure_weight >= 0 && options.structure_weight <= 1))
    throw PreconditionError("structural clustering: structure weight must be in [0, 1]");
  return std::make_unique<StructuralClustering>(options);
}

}  // namespace partsynth

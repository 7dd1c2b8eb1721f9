#include "partsynth/coanalysis/segmentation/ncuts_segmentation.h"

#include <cmath>

#include "partsynth/coanalysis/segmentation/segment_postprocess.h"
#include "partsynth/coanalysis/segmentation/spectral_embedding.h"
#include "partsynth/geometry/dual_graph.h"

namespace partsynth {
namespace {

class NCutsSegmentation : public SegmentationAlgorithm {
 public:
  explicit NCutsSegmentation(const NCutsOptions& o) : options_(o) {}
  std::string name() const override { return "ncuts"; }
  bool reads_geometry_only() const override { return true; }

  std::vector<int> segment(const Shape& shape, int n_segments) const override {
    check_segment_request(name(), shape, n_segments);
    const DualGraph dual = dual_graph(shape.mesh.V, shape.mesh.F);
    const AffinityGraph g = affinity_graph(shape, dual, options_.affinity);
    return segment_graph(g, n_segments, options_);
  }

  static std::vector<int> segment_graph(const AffinityGraph& g, int n_segments,
                                        const NCutsOptions& options) {
    const std::vector<int> k_per = segments_per_component(g, n_segments);
    std::vector<std::vector<int>> members(g.num_components);
    for (int f = 0; f < g.n; ++f) members[g.component[f]].push_back(f);
    std::vector<int> labels(g.n, 0);
    int next = 0;
    int total = 0;
    for (int c = 0; c < g.num_components; ++c) {
      const std::vector<int>& faces = members[c];
      const int k = k_per[c];
      total += k;
      if (k <= 1) {
        for (int f : faces) labels[f] = next;
        ++next;
        continue;
      }
      Eigen::MatrixXd U = smallest_eigenvectors(g, faces, k);
      for (Eigen::Index i = 0; i < U.rows(); ++i) {
        const double nrm = U.row(i).norm();
        if (nrm > 0 && std::isfinite(nrm)) U.row(i) /= nrm;
      }
      const KMeansResult km = kmeans(U, k, options.kmeans);
      for (size_t i = 0; i < faces.size(); ++i) labels[faces[i]] = next + km.assignment[i];
      next += k;
    }
    enforce_segment_count(g, labels, total, options.min_area_fraction);
    return labels;
  }

 private:
  NCutsOptions options_;
};

}  // namespace

std::vector<int> ncuts_segment_graph(const AffinityGraph& g, int n_segments,
                                     const NCutsOptions& options) {
  return NCutsSegmentation::segment_graph(g, n_segments, options);
}

std::unique_ptr<SegmentationAlgorithm> make_ncuts_segmentation(const NCutsOptions& options) {
  return std::make_unique<NCutsSegmentation>(options);
}

}  // namespace partsynth

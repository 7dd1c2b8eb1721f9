// Tested by tests/coanalysis/segmentation/ncuts_segmentation_test.cpp (beside the one-shot
// normalized cuts).
#include <algorithm>

#include "partsynth/coanalysis/segmentation/ncuts_segmentation.h"
#include "partsynth/coanalysis/segmentation/segment_postprocess.h"
#include "partsynth/coanalysis/segmentation/spectral_embedding.h"
#include "partsynth/geometry/dual_graph.h"

namespace partsynth {
namespace {

class NCutsRecursiveSegmentation : public SegmentationAlgorithm {
 public:
  explicit NCutsRecursiveSegmentation(const NCutsOptions& o) : options_(o) {}
  std::string name() const override { return "ncuts-recursive"; }
  bool reads_geometry_only() const override { return true; }

  std::vector<int> segment(const Shape& shape, int n_segments) const override {
    check_segment_request(name(), shape, n_segments);
    const DualGraph dual = dual_graph(shape.mesh.V, shape.mesh.F);
    const AffinityGraph g = affinity_graph(shape, dual, options_.affinity);
    const int target = std::max(n_segments, g.num_components);
    std::vector<int> labels(g.component.data(), g.component.data() + g.n);

    struct Candidate {
      std::vector<int> faces;
      Bisection split;
      double delta = 0;  // change of Σ cut/vol when split
      bool evaluated = false;
    };
    std::vector<Candidate> segs(g.num_components);
    for (int f = 0; f < g.n; ++f) segs[labels[f]].faces.push_back(f);

    auto cost = [&](const std::vector<int>& faces, const std::vector<char>* side, int which) {
      // cut(S, V\S) / vol(S) of the subset (faces, or the part of it with side == which).
      std::vector<char> in(g.n, 0);
      for (size_t i = 0; i < faces.size(); ++i)
        if (!side || (*side)[i] == which) in[faces[i]] = 1;
      double cut = 0, vol = 0;
      for (size_t i = 0; i < faces.size(); ++i) {
        const int f = faces[i];
        if (!in[f]) continue;
        vol += g.degree[f];
        for (int k = g.offset[f]; k < g.offset[f + 1]; ++k)
          if (!in[g.nbr[k]]) cut += g.w[k];
      }
      return vol > 0 ? cut / vol : 0.0;
    };
    auto evaluate = [&](Candidate& c) {
      c.evaluated = true;
      c.split = fiedler_bisection(g, c.faces);
      if (!c.split.ok) return;
      c.delta = cost(c.faces, &c.split.side, 0) + cost(c.faces, &c.split.side, 1) -
                cost(c.faces, nullptr, 0);
    };
    int count = g.num_components;
    while (count < target) {
      int pick = -1;
      for (size_t s = 0; s < segs.size(); ++s) {
        if (!segs[s].evaluated) evaluate(segs[s]);
        if (!segs[s].split.ok) continue;
        if (pick < 0 || segs[s].delta < segs[pick].delta) pick = static_cast<int>(s);
      }
      if (pick < 0) break;
      Candidate a, b;
      for (size_t i = 0; i < segs[pick].faces.size(); ++i)
        (segs[pick].split.side[i] ? b : a).faces.push_back(segs[pick].faces[i]);
      segs[pick] = std::move(a);
      segs.push_back(std::move(b));
      ++count;
    }
    for (size_t s = 0; s < segs.size(); ++s)
      for (int f : segs[s].faces) labels[f] = static_cast<int>(s);
    enforce_segment_count(g, labels, target, options_.min_area_fraction);
    return labels;
  }

 private:
  NCutsOptions options_;
};

}  // namespace

std::unique_ptr<SegmentationAlgorithm> make_ncuts_recursive_segmentation(
    const NCutsOptions& options) {
  return std::make_unique<NCutsRecursiveSegmentation>(options);
}

}  // namespace partsynth

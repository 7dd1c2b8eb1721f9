#include "partsynth/coanalysis/segmentation/label_segmentation.h"

#include "partsynth/coanalysis/segmentation/affinity_graph.h"
#include "partsynth/coanalysis/segmentation/segment_postprocess.h"
#include "partsynth/core/error.h"
#include "partsynth/geometry/dual_graph.h"

namespace partsynth {
namespace {

/// Segment id per face: label index + 1, 0 for unlabeled faces (label_segment_id).
std::vector<int> imported_labels(const std::string& algo, const Shape& shape) {
  const int nf = shape.num_faces();
  if (nf < 1) throw PreconditionError(algo + ": shape " + shape.name + ": the mesh has no faces");
  if (shape.labels.size() != nf || (shape.labels.array() < 0).all())
    throw UsageError(algo + ": shape " + shape.name +
                     " has no labels (import it with labels, or choose another method)");
  std::vector<int> ids(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) ids[static_cast<size_t>(f)] = label_segment_id(shape.labels[f]);
  return ids;
}

class LabelSegmentation : public SegmentationAlgorithm {
 public:
  std::string name() const override { return "labels"; }
  std::vector<int> segment(const Shape& shape, int) const override {
    return imported_labels(name(), shape);
  }
};

class LabelSplitSegmentation : public SegmentationAlgorithm {
 public:
  std::string name() const override { return "labels-split"; }
  std::vector<int> segment(const Shape& shape, int) const override {
    std::vector<int> labels = imported_labels(name(), shape);
    const AffinityGraph g = affinity_graph(shape, dual_graph(shape.mesh.V, shape.mesh.F));
    split_disconnected(g, labels);
    return labels;
  }
};

class ComponentSegmentation : public SegmentationAlgorithm {
 public:
  std::string name() const override { return "components"; }
  std::vector<int> segment(const Shape& shape, int) const override {
    const int nf = shape.num_faces();
    if (nf < 1)
      throw PreconditionError(name() + ": shape " + shape.name + ": the mesh has no faces");
    std::vector<int> labels;
    if (shape.components.size() == nf) {
      labels.assign(shape.components.data(), shape.components.data() + nf);
    } else {
      int count = 0;
      const Eigen::VectorXi c = dual_components(dual_graph(shape.mesh.V, shape.mesh.F), &count);
      labels.assign(c.data(), c.data() + nf);
    }
    compact_labels(labels);
    return labels;
  }
};

}  // namespace

int label_segment_id(int label) { return label < 0 ? 0 : label + 1; }

std::unique_ptr<SegmentationAlgorithm> make_label_segmentation() {
  return std::make_unique<LabelSegmentation>();
}
std::unique_ptr<SegmentationAlgorithm> make_label_split_segmentation() {
  return std::make_unique<LabelSplitSegmentation>();
}
std::unique_ptr<SegmentationAlgorithm> make_component_segmentation() {
  return std::make_unique<ComponentSegmentation>();
}

}  // namespace partsynth

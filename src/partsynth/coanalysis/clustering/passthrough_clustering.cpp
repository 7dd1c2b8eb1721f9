// Tested by tests/coanalysis/segmentation/label_segmentation_test.cpp (labels + passthrough keeps a
// labeled collection).
#include "partsynth/coanalysis/clustering/passthrough_clustering.h"

#include <map>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

class PassthroughClustering : public ClusteringAlgorithm {
 public:
  std::string name() const override { return "passthrough"; }
  bool requires_features() const override { return false; }
  std::vector<std::vector<int>> cluster(const ClusteringInput& input) const override {
    if (!input.shapes || !input.segments || input.segments->size() != input.shapes->size())
      throw PreconditionError("passthrough clustering: a segmentation per shape is required");
    std::map<int, int> dense;
    for (size_t s = 0; s < input.shapes->size(); ++s) {
      const auto& seg = (*input.segments)[s];
      if (static_cast<int>(seg.size()) != (*input.shapes)[s].num_faces())
        throw PreconditionError("passthrough clustering: shape " + (*input.shapes)[s].name +
                                ": segmentation has " + std::to_string(seg.size()) +
                                " entries but the mesh has " +
                                std::to_string((*input.shapes)[s].num_faces()) + " faces");
      for (int id : seg) {
        if (id < 0)
          throw PreconditionError("passthrough clustering: shape " + (*input.shapes)[s].name +
                                  ": negative segment id");
        dense.emplace(id, 0);
      }
    }
    int next = 0;
    for (auto& [id, label] : dense) label = next++;
    std::vector<std::vector<int>> out = *input.segments;
    for (auto& shape_labels : out)
      for (int& l : shape_labels) l = dense.at(l);
    return out;
  }
};

}  // namespace

std::unique_ptr<ClusteringAlgorithm> make_passthrough_clustering() {
  return std::make_unique<PassthroughClustering>();
}

}  // namespace partsynth

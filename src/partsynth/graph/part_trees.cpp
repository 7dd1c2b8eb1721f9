#include "partsynth/graph/part_trees.h"

namespace partsynth {

PartTrees::PartTrees(const Mesh& mesh, const std::vector<PartNode>& parts)
    : mesh_(mesh), parts_(&parts), trees_(parts.size()) {}

const ObbTree& PartTrees::tree(int i) {
  auto& t = trees_[static_cast<size_t>(i)];
  if (!t) t = std::make_unique<ObbTree>(ObbTree::build(mesh_.V, mesh_.F, (*parts_)[i].faces));
  return *t;
}

void PartTrees::reset(const std::vector<PartNode>& parts) {
  parts_ = &parts;
  trees_.clear();
  trees_.resize(parts.size());
}

}  // namespace partsynth

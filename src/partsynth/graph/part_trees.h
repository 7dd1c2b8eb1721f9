#pragma once
/// OBB trees of a shape's parts, built on first use (most part pairs never need one).
#include <memory>
#include <mutex>
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/obb_tree.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

class PartTrees {
 public:
  PartTrees(const Mesh& mesh, const std::vector<PartNode>& parts);
  /// The OBB tree of part i over its faces (built once, thesis §4.3.1).
  const ObbTree& tree(int i);
  /// Forget all trees (after the parts changed).
  void reset(const std::vector<PartNode>& parts);

 private:
  const Mesh& mesh_;
  const std::vector<PartNode>* parts_;
  std::vector<std::unique_ptr<ObbTree>> trees_;
};

}  // namespace partsynth

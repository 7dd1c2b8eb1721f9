#pragma once
/// A shape of the collection: mesh, per-face labels and per-face component ids.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "partsynth/core/mesh.h"

namespace partsynth {

/// One shape. `labels` and `components` have one entry per face of `mesh`.
struct Shape {
  std::string name;         ///< unique within a collection (file stem by default)
  std::string source_path;  ///< file it was read from ("" when generated)
  Mesh mesh;
  Eigen::VectorXi labels;      ///< #F label indices into the collection's LabelSet, -1 = unlabeled
  Eigen::VectorXi components;  ///< #F source object/group/connected-mesh id, 0-based
  std::vector<std::string> component_names;  ///< optional name per component id

  int num_faces() const { return mesh.num_faces(); }
  /// True when every face has a label >= 0.
  bool fully_labeled() const;
  /// Number of distinct component ids.
  int num_components() const;
};

}  // namespace partsynth

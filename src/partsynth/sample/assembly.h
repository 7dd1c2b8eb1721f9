#pragma once
/// Assembling generated parts into a labelled Shape (one component per part).
#include <string>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/mesh.h"
#include "partsynth/core/shape.h"

namespace partsynth::sample {

/// Collects parts (each one component made of one or more closed shells) and builds the Shape.
class ShapeAssembler {
 public:
  /// `labels` must outlive the assembler; part labels are looked up in it by name.
  explicit ShapeAssembler(const LabelSet& labels) : labels_(labels) {}

  /// Append part `component_name` labelled `label` made of `shells`; returns its component id.
  /// Throws PreconditionError when `label` is not in the label set.
  int add_part(const std::string& component_name, const std::string& label,
               const std::vector<Mesh>& shells);
  /// Single-shell overload.
  int add_part(const std::string& component_name, const std::string& label, const Mesh& shell);

  /// The shape called `name`. With `ground`, the whole shape is translated along y so that its
  /// lowest vertex lies exactly at y = 0.
  Shape finish(const std::string& name, bool ground = true) const;

 private:
  const LabelSet& labels_;
  std::vector<Mesh> meshes_;
  std::vector<int> mesh_label_, mesh_component_;
  std::vector<std::string> names_;
};

}  // namespace partsynth::sample

#pragma once
/// Collection-wide label names and colors (thesis §4.2: one label set for the whole collection).
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace partsynth {

/// RGB color in [0,1].
using Color = std::array<float, 3>;

/// The labels of a collection. A label is an index into `names`; -1 means "unlabeled".
struct LabelSet {
  std::vector<std::string> names;
  std::vector<Color> colors;

  int size() const { return static_cast<int>(names.size()); }
  /// Index of the label called `name`, or nullopt.
  std::optional<int> find(const std::string& name) const;
  /// Index of `name`, adding it (with the next palette color) if absent.
  int add(const std::string& name);
};

/// A distinct, stable color for label index i (a qualitative palette, cycled).
Color palette_color(int i);

}  // namespace partsynth

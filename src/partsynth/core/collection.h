#pragma once
/// A collection: shapes of one family sharing one label set.
#include <optional>
#include <string>
#include <vector>

#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

struct Collection {
  std::string family;  ///< e.g. "chairs"; informational
  LabelSet labels;
  std::vector<Shape> shapes;

  /// Index of the shape called `name`, or nullopt.
  std::optional<int> find(const std::string& name) const;
};

}  // namespace partsynth

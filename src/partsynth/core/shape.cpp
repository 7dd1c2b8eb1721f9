#include "partsynth/core/shape.h"

#include <algorithm>
#include <vector>

namespace partsynth {

bool Shape::fully_labeled() const {
  return labels.size() == num_faces() && (labels.size() == 0 || labels.minCoeff() >= 0);
}

int Shape::num_components() const {
  // Counted, not taken as the largest id + 1: ids may be sparse (a PLY component 2147483647).
  std::vector<int> ids(components.data(), components.data() + components.size());
  std::sort(ids.begin(), ids.end());
  return static_cast<int>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

}  // namespace partsynth

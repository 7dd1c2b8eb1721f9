#include "partsynth/core/shape.h"

namespace partsynth {

bool Shape::fully_labeled() const {
  return labels.size() == num_faces() && (labels.size() == 0 || labels.minCoeff() >= 0);
}

int Shape::num_components() const {
  return components.size() == 0 ? 0 : components.maxCoeff() + 1;
}

}  // namespace partsynth

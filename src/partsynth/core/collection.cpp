// Tested by tests/store/database_test.cpp (collections stored and loaded).
#include "partsynth/core/collection.h"

namespace partsynth {

std::optional<int> Collection::find(const std::string& name) const {
  for (size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

}  // namespace partsynth

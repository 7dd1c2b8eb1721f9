// Tested by tests/coanalysis/segmentation/ncuts_segmentation_test.cpp (known and unknown method
// names).
#include "partsynth/coanalysis/segmentation/segmentation_registry.h"

#include <functional>
#include <utility>

#include "partsynth/coanalysis/segmentation/auto_segmentation.h"
#include "partsynth/coanalysis/segmentation/label_segmentation.h"
#include "partsynth/coanalysis/segmentation/ncuts_segmentation.h"
#include "partsynth/core/error.h"

namespace partsynth {
namespace {

using Factory = std::function<std::unique_ptr<SegmentationAlgorithm>()>;

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> r = {
      {"auto", [] { return make_auto_segmentation(); }},
      {"ncuts", [] { return make_ncuts_segmentation(); }},
      {"ncuts-recursive", [] { return make_ncuts_recursive_segmentation(); }},
      {"labels", [] { return make_label_segmentation(); }},
      {"labels-split", [] { return make_label_split_segmentation(); }},
      {"components", [] { return make_component_segmentation(); }},
  };
  return r;
}

}  // namespace

std::unique_ptr<SegmentationAlgorithm> make_segmentation_algorithm(const std::string& name) {
  for (const auto& [n, make] : registry())
    if (n == name) return make();
  std::string list;
  for (const auto& [n, make] : registry()) list += (list.empty() ? "" : ", ") + n;
  throw UsageError("unknown segmentation method '" + name + "' (expected: " + list + ")");
}

std::vector<std::string> segmentation_algorithm_names() {
  std::vector<std::string> names;
  for (const auto& [n, make] : registry()) names.push_back(n);
  return names;
}

bool segmentation_ignores_count(const std::string& name) {
  return name == "labels" || name == "labels-split" || name == "components";
}

}  // namespace partsynth

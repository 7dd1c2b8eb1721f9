#pragma once
/// The individual segmentation algorithms by name (thesis §5.2: the list of options offered at
/// start-up; add a line to the registry to offer a new ISegmentationAlgorithm).
#include <memory>
#include <string>
#include <vector>

#include "partsynth/coanalysis/segmentation/segmentation_algorithm.h"

namespace partsynth {

/// The algorithm called `name` with its default options ("ncuts", "ncuts-recursive", "labels",
/// "labels-split", "components", …; see segmentation_algorithm_names()).
/// @throws UsageError "unknown segmentation method 'X' (expected: a, b, …)".
std::unique_ptr<SegmentationAlgorithm> make_segmentation_algorithm(const std::string& name);

/// Every registered name, in the order offered to users.
std::vector<std::string> segmentation_algorithm_names();

/// True when the algorithm derives its segments from the shape's data and ignores n
/// ("labels", "labels-split", "components").
bool segmentation_ignores_count(const std::string& name);

}  // namespace partsynth

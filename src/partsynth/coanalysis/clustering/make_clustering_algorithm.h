#pragma once
/// The registry of segment clustering algorithms (thesis §5.2: "an instance of the class only
/// needs to be added to the list of options").
#include <memory>
#include <string>
#include <vector>

#include "partsynth/coanalysis/clustering/clustering_algorithm.h"

namespace partsynth {

/// "histogram", "structural" or "passthrough" with default options.
/// @throws UsageError naming the known algorithms for any other name.
std::unique_ptr<ClusteringAlgorithm> make_clustering_algorithm(const std::string& name);

/// The names make_clustering_algorithm accepts, in menu order.
std::vector<std::string> clustering_algorithm_names();

}  // namespace partsynth

// Tested by tests/coanalysis/clustering/histogram_clustering_test.cpp (known and unknown algorithm
// names).
#include "partsynth/coanalysis/clustering/make_clustering_algorithm.h"

#include "partsynth/coanalysis/clustering/histogram_clustering.h"
#include "partsynth/coanalysis/clustering/passthrough_clustering.h"
#include "partsynth/coanalysis/clustering/structural_clustering.h"
#include "partsynth/core/error.h"

namespace partsynth {

std::vector<std::string> clustering_algorithm_names() {
  return {"histogram", "structural", "passthrough"};
}

std::unique_ptr<ClusteringAlgorithm> make_clustering_algorithm(const std::string& name) {
  if (name == "histogram") return make_histogram_clustering();
  if (name == "structural") return make_structural_clustering();
  if (name == "passthrough") return make_passthrough_clustering();
  std::string known;
  for (const auto& n : clustering_algorithm_names()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown clustering algorithm '" + name + "' (known: " + known + ")");
}

}  // namespace partsynth

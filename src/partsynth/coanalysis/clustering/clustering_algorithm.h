#pragma once
/// Segment clustering (thesis §4.2.3, §5.2 IClusteringAlgorithm): the segments of all shapes get
/// labels consistent across the collection. Algorithms are pluggable.
#include <string>
#include <vector>

#include "partsynth/coanalysis/features/face_features.h"
#include "partsynth/core/shape.h"

namespace partsynth {

/// The inputs of §5.2's Cluster(meshList, featureList, segmentList, nClusters, featureWeights,
/// autoclusters). `features` is empty when the algorithm does not require features.
struct ClusteringInput {
  const std::vector<Shape>* shapes = nullptr;
  const std::vector<FaceFeatures>* features = nullptr;      ///< per shape (same order) or empty
  const std::vector<std::vector<int>>* segments = nullptr;  ///< per shape: segment id per face
  int n_clusters = 0;
  std::vector<double> feature_weights;  ///< per feature column; 0 disables
  bool auto_clusters = false;           ///< estimate the number of clusters (eigengap)
};

class ClusteringAlgorithm {
 public:
  virtual ~ClusteringAlgorithm() = default;
  virtual std::string name() const = 0;
  /// True when cluster() reads input.features (feature computation can be skipped otherwise).
  virtual bool requires_features() const = 0;
  /// Per shape: a cluster label 0..k-1 for every face.
  virtual std::vector<std::vector<int>> cluster(const ClusteringInput& input) const = 0;
};

}  // namespace partsynth

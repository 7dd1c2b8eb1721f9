#pragma once
/// k-means clustering of the rows of a matrix (Lloyd's algorithm, k-means++ seeding), used by
/// the spectral methods (thesis §2.4 step 4: cluster the rows of the eigenvector matrix) and
/// by the Shape Context quantization (§5.2). It sits in geometry/, below coanalysis/, because
/// three co-analysis folders use it and clustering/ includes features/: in clustering/ it would
/// make features/ and segmentation/ include the folder that includes them.
#include <Eigen/Core>
#include <cstdint>

namespace partsynth {

struct KMeansOptions {
  int max_iterations = 100;
  int restarts = 3;        ///< best of several seedings (lowest within-cluster sum of squares)
  std::uint64_t seed = 1;  ///< deterministic for a given seed
};

struct KMeansResult {
  Eigen::VectorXi assignment;  ///< cluster 0..k-1 per row; every cluster non-empty
  Eigen::MatrixXd centers;     ///< k × d
  double inertia = 0;          ///< within-cluster sum of squared distances
};

/// Cluster the rows of `X` (n × d) into k = min(k, number of distinct rows) clusters.
/// @throws PreconditionError when X has no rows or k < 1.
KMeansResult kmeans(const Eigen::MatrixXd& X, int k, const KMeansOptions& options = {});

}  // namespace partsynth

#pragma once
/// The last step of spectral segment clustering (thesis §2.4 step 4, §4.2.3): k-means of the
/// embedded segments, made robust to what real collections contain. Plain k-means of NJW rows
/// gives a cluster to any small group of outlier segments that sits apart in the embedding (a
/// bolt, a cap, a stray fragment of one shape), and the k − 1 meaningful parts then share the
/// remaining clusters: on repository models "99.9 % of the faces in one label". Here a label must
/// be *supported*: it has to occur in a stated share of the shapes, and segments too small to
/// matter do not shape the clusters.
///
/// 1. Segments below `small_segment_share` of their shape's area are set aside (unless fewer than
///    k segments would remain).
/// 2. k-means of the remaining rows. A cluster whose segments come from fewer than
///    required_support(shapes) shapes is dissolved: its segments are set aside as outliers and
///    k-means runs again with the same k on the rest (up to `rounds` times), so the k labels go to
///    parts that recur across the collection.
/// 3. Every set-aside segment joins the supported cluster whose centre is nearest to its row.
#include <vector>

#include <Eigen/Core>

#include "partsynth/geometry/kmeans.h"

namespace partsynth {

struct SupportOptions {
  /// A label must occur in at least this share of the shapes (see required_support).
  double min_shape_share = 0.1;
  /// Segments below this share of their shape's area are assigned after the clustering.
  double small_segment_share = 0.01;
  int rounds = 4;  ///< k-means rounds that may dissolve unsupported clusters
};

struct SupportNode {
  int shape = 0;          ///< the segment's shape
  double area_share = 1;  ///< its share of its shape's area
};

/// The number of shapes a label must occur in: ceil(share · shapes), and at least 3 shapes in a
/// collection of 10 or more, 2 in one of 4 or more (a label of one or two shapes is no
/// correspondence), 1 otherwise.
int required_support(int num_shapes, double share);

/// A cluster 0..k'-1 per row of U (k' <= k, numbered by first appearance). Rows are normalized
/// to unit length first (NJW; zero rows stay zero).
/// @param U  n × k spectral embedding (eigenvectors of the k smallest eigenvalues of L_sym)
/// @throws PreconditionError when k < 1 or the node count differs from U's rows.
Eigen::VectorXi supported_clusters(const Eigen::MatrixXd& U, const std::vector<SupportNode>& nodes,
                                   int num_shapes, int k, const SupportOptions& options,
                                   const KMeansOptions& kmeans_options);

}  // namespace partsynth

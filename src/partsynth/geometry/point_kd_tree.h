#pragma once
/// Nearest-neighbour queries over a fixed set of 3D points: a k-d tree (nanoflann) behind a
/// small interface. Only nanoflann's KDTreeSingleIndexAdaptor constructor and knnSearch are
/// used, the part of its API that is the same in nanoflann 1.4 (Debian 12) and 1.5 and later
/// (Debian 13), where SearchParams became SearchParameters and the Eigen adaptor's `index`
/// member became `index_`.
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace partsynth {

class PointKdTree {
 public:
  /// The tree over the rows of `points` (#P×3), which it keeps.
  explicit PointKdTree(Eigen::MatrixXd points);
  ~PointKdTree();
  PointKdTree(PointKdTree&&) noexcept;
  PointKdTree& operator=(PointKdTree&&) noexcept;
  PointKdTree(const PointKdTree&) = delete;
  PointKdTree& operator=(const PointKdTree&) = delete;

  /// Number of points.
  int size() const;
  /// The points, as given.
  const Eigen::MatrixXd& points() const;

  /// The k nearest points to `p`, nearest first: their row indices into `index` and squared
  /// distances into `distance2` (both at least k long). Returns how many were found,
  /// min(k, size()).
  int nearest(const Eigen::Vector3d& p, int k, int* index, double* distance2) const;

  /// The row index of the point nearest to `p` (-1 for an empty tree); its squared distance in
  /// `distance2` when non-null.
  int nearest(const Eigen::Vector3d& p, double* distance2 = nullptr) const;

  /// The row indices of every point within `radius` of `p` (distance <= radius), in no order.
  void within(const Eigen::Vector3d& p, double radius, std::vector<int>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace partsynth

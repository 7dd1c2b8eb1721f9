#include "partsynth/geometry/point_kd_tree.h"

#include <limits>
#include <vector>

#include <nanoflann.hpp>

namespace partsynth {

struct PointKdTree::Impl {
  /// nanoflann's dataset interface over the rows of P.
  struct Cloud {
    Eigen::MatrixXd P;
    size_t kdtree_get_point_count() const { return static_cast<size_t>(P.rows()); }
    double kdtree_get_pt(size_t i, size_t d) const {
      return P(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(d));
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;  // let nanoflann compute the bounding box
    }
  };
  using Metric = nanoflann::L2_Simple_Adaptor<double, Cloud, double, size_t>;
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<Metric, Cloud, 3, size_t>;

  Cloud cloud;  // before `tree`, which refers to it
  Tree tree;

  explicit Impl(Eigen::MatrixXd P)
      : cloud{std::move(P)}, tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
};

PointKdTree::PointKdTree(Eigen::MatrixXd points)
    : impl_(std::make_unique<Impl>(std::move(points))) {}
PointKdTree::~PointKdTree() = default;
PointKdTree::PointKdTree(PointKdTree&&) noexcept = default;
PointKdTree& PointKdTree::operator=(PointKdTree&&) noexcept = default;

int PointKdTree::size() const { return static_cast<int>(impl_->cloud.P.rows()); }
const Eigen::MatrixXd& PointKdTree::points() const { return impl_->cloud.P; }

int PointKdTree::nearest(const Eigen::Vector3d& p, int k, int* index, double* distance2) const {
  if (k <= 0 || size() == 0) return 0;
  std::vector<size_t> idx(static_cast<size_t>(k));
  const size_t found =
      impl_->tree.knnSearch(p.data(), static_cast<size_t>(k), idx.data(), distance2);
  for (size_t i = 0; i < found; ++i) index[i] = static_cast<int>(idx[i]);
  return static_cast<int>(found);
}

int PointKdTree::nearest(const Eigen::Vector3d& p, double* distance2) const {
  int i = -1;
  double d2 = std::numeric_limits<double>::infinity();
  if (nearest(p, 1, &i, &d2) == 0) i = -1;
  if (distance2) *distance2 = d2;
  return i;
}

void PointKdTree::within(const Eigen::Vector3d& p, double radius, std::vector<int>& out) const {
  out.clear();
  if (size() == 0 || !(radius >= 0)) return;
  const double r2 = radius * radius;  // the L2 adaptors compare squared distances
#if defined(NANOFLANN_VERSION) && NANOFLANN_VERSION >= 0x150
  std::vector<nanoflann::ResultItem<size_t, double>> found;
  impl_->tree.radiusSearch(p.data(), r2, found, nanoflann::SearchParameters(0, false));
  for (const auto& hit : found) out.push_back(static_cast<int>(hit.first));
#else
  std::vector<std::pair<size_t, double>> found;
  impl_->tree.radiusSearch(p.data(), r2, found, nanoflann::SearchParams(32, 0, false));
  for (const auto& hit : found) out.push_back(static_cast<int>(hit.first));
#endif
}

}  // namespace partsynth

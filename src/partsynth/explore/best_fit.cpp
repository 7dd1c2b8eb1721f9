#include "partsynth/explore/best_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

/// A bounded list of the k best (distance, index) pairs, ascending.
template <class Item>
class TopK {
 public:
  explicit TopK(int k) : k_(static_cast<size_t>(std::max(k, 1))) { items_.reserve(k_ + 1); }
  bool full() const { return items_.size() == k_; }
  /// The distance a candidate must beat (strictly) to enter.
  double bound() const {
    return full() ? items_.back().distance : std::numeric_limits<double>::infinity();
  }
  /// Insert; candidates arrive in increasing index order, so on equal distances the one already
  /// present stays ahead.
  void push(const Item& item) {
    if (full() && !(item.distance < items_.back().distance)) return;
    auto it = std::upper_bound(items_.begin(), items_.end(), item.distance,
                               [](double d, const Item& x) { return d < x.distance; });
    items_.insert(it, item);
    if (items_.size() > k_) items_.pop_back();
  }
  std::vector<Item> take() { return std::move(items_); }

 private:
  size_t k_;
  std::vector<Item> items_;
};

}  // namespace

std::vector<RelationTally> shape_tallies(const CollectionAnalysis& analysis, int shape) {
  std::vector<RelationTally> t(analysis.relations.size());
  for (size_t r = 0; r < analysis.relations.size(); ++r) {
    const Relation& rel = analysis.relations[r];
    t[r].sum = Eigen::VectorXd::Zero(rel.num_params);
    for (size_t i = 0; i < rel.edges.size(); ++i)
      if (rel.edges[i].shape == shape) {
        t[r].count += 1;
        if (rel.num_params > 0)
          t[r].sum += rel.scores.row(static_cast<Eigen::Index>(i)).transpose();
      }
  }
  return t;
}

BestFitIndex::BestFitIndex(std::vector<Block> blocks, std::vector<double> data,
                           std::vector<Relation> relations)
    : blocks_(std::move(blocks)), data_(std::move(data)) {
  dim_ = 0;
  for (const Block& b : blocks_) dim_ = std::max(dim_, b.offset + b.num_params + 1);
  n_ = dim_ > 0 ? static_cast<int>(data_.size() / static_cast<size_t>(dim_)) : 0;
  int num_rel = static_cast<int>(relations.size());
  for (const Block& b : blocks_) num_rel = std::max(num_rel, b.relation + 1);
  block_of_relation_.assign(num_rel, -1);
  midpoint_.resize(num_rel);
  count_min_.assign(num_rel, 0);
  count_max_.assign(num_rel, 0);
  for (size_t i = 0; i < blocks_.size(); ++i)
    block_of_relation_[blocks_[i].relation] = static_cast<int>(i);
  for (size_t r = 0; r < relations.size(); ++r) {
    const Relation& rel = relations[r];
    midpoint_[r] = rel.num_params > 0 ? Eigen::VectorXd((rel.score_min + rel.score_max) / 2.0)
                                      : Eigen::VectorXd();
    count_min_[r] = rel.edges_per_shape_min;
    count_max_[r] = rel.edges_per_shape_max;
  }
}

BestFitIndex::BestFitIndex(const CollectionAnalysis& analysis) {
  const int nrel = static_cast<int>(analysis.relations.size());
  std::vector<Block> blocks;
  int offset = 0;
  for (int r = 0; r < nrel; ++r) {
    const Relation& rel = analysis.relations[r];
    if (rel.num_params == 0 && rel.edges_per_shape_max == rel.edges_per_shape_min) continue;
    blocks.push_back({r, offset, rel.num_params});
    offset += rel.num_params + 1;
  }
  *this = BestFitIndex(std::move(blocks), {}, analysis.relations);
  dim_ = offset;
  n_ = static_cast<int>(analysis.graphs.size());
  data_.assign(static_cast<size_t>(n_) * static_cast<size_t>(dim_), 0.0);
  // Tally every shape's edges per relation in one pass over the relations.
  std::vector<std::vector<RelationTally>> tallies(n_, std::vector<RelationTally>(nrel));
  for (int r = 0; r < nrel; ++r) {
    const Relation& rel = analysis.relations[r];
    for (int s = 0; s < n_; ++s) tallies[s][r].sum = Eigen::VectorXd::Zero(rel.num_params);
    for (size_t i = 0; i < rel.edges.size(); ++i) {
      RelationTally& t = tallies[rel.edges[i].shape][r];
      t.count += 1;
      if (rel.num_params > 0) t.sum += rel.scores.row(static_cast<Eigen::Index>(i)).transpose();
    }
  }
  for (int s = 0; s < n_; ++s) {
    const std::vector<double> v = encode(tallies[s]);
    std::copy(v.begin(), v.end(), data_.begin() + static_cast<std::ptrdiff_t>(s) * dim_);
  }
}

std::vector<double> BestFitIndex::encode(const std::vector<RelationTally>& tallies) const {
  std::vector<double> v(static_cast<size_t>(dim_), 0.0);
  for (const Block& b : blocks_) {
    const size_t r = static_cast<size_t>(b.relation);
    const RelationTally* t = r < tallies.size() ? &tallies[r] : nullptr;
    const int count = t ? t->count : 0;
    for (int j = 0; j < b.num_params; ++j) {
      double y;
      if (count > 0 && t->sum.size() == b.num_params)
        y = t->sum[j] / count;  // eq. 4.11, first case
      else
        y = r < midpoint_.size() && midpoint_[r].size() == b.num_params ? midpoint_[r][j] : 0.0;
      v[static_cast<size_t>(b.offset + j)] = y;
    }
    const int lo = r < count_min_.size() ? count_min_[r] : 0;
    const int hi = r < count_max_.size() ? count_max_[r] : 0;
    v[static_cast<size_t>(b.offset + b.num_params)] =
        hi > lo ? double(count - lo) / double(hi - lo) : 0.0;  // eq. 4.12 without ω
  }
  return v;
}

std::vector<ShapeFit> BestFitIndex::nearest(const double* query, double omega, int k,
                                            int exclude_shape) const {
  if (k < 1) throw UsageError("best fit: k must be >= 1 (got " + std::to_string(k) + ")");
  if (!(omega >= 0.0) || !std::isfinite(omega))
    throw UsageError("best fit: omega must be a finite value >= 0");
  TopK<ShapeFit> top(k);
  const double w2 = omega * omega;
  const size_t nb = blocks_.size();
  for (int i = 0; i < n_; ++i) {
    if (i == exclude_shape) continue;
    const double* x = row(i);
    const double bound = top.bound();
    double total = 0.0;
    size_t b = 0;
    for (; b < nb; ++b) {
      const Block& blk = blocks_[b];
      const double* xb = x + blk.offset;
      const double* qb = query + blk.offset;
      double s = 0.0;
      for (int j = 0; j < blk.num_params; ++j) {
        const double d = qb[j] - xb[j];
        s += d * d;
      }
      const double dz = qb[blk.num_params] - xb[blk.num_params];
      s += w2 * dz * dz;
      total += std::sqrt(s);  // eq. 4.13: sum of per-relation norms
      if (total >= bound) break;
    }
    if (b == nb) top.push({i, total});
  }
  return top.take();
}

std::vector<EdgeFit> nearest_edges(const Relation& rel, const Eigen::VectorXd& y, int k,
                                   int exclude_shape) {
  if (k < 1) throw UsageError("best fit: k must be >= 1 (got " + std::to_string(k) + ")");
  if (rel.num_params == 0) throw UsageError("best fit: the relation has no exploration parameters");
  if (y.size() != rel.num_params)
    throw UsageError("best fit: expected " + std::to_string(rel.num_params) + " parameters, got " +
                     std::to_string(y.size()));
  TopK<EdgeFit> top(k);
  const int m = rel.num_params;
  for (Eigen::Index i = 0; i < rel.scores.rows(); ++i) {
    const RelationEdge& e = rel.edges[static_cast<size_t>(i)];
    if (e.shape == exclude_shape) continue;
    double s = 0.0;
    for (int j = 0; j < m; ++j) {
      const double d = y[j] - rel.scores(i, j);
      s += d * d;
    }
    top.push({e.shape, e.edge, static_cast<int>(i), std::sqrt(s)});  // eq. 4.10
  }
  return top.take();
}

}  // namespace partsynth

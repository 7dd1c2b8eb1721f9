#pragma once
/// Finding the shapes and edges of the collection that best fit altered parameters
/// (thesis §4.4.2, eq. 4.10–4.13).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "partsynth/param/collection_analysis.h"
#include "partsynth/param/relation.h"

namespace partsynth {

/// Settings of a best-fit query.
struct BestFitOptions {
  /// false: best edges of the selected edge's relation (eq. 4.10); true: best shapes over every
  /// relation of the collection (eq. 4.11–4.13).
  bool all_relations = false;
  double omega = 0.2;      ///< ω ≥ 0 of eq. 4.12: weight of the part-count term
  int k = 5;               ///< how many results (≥ 1)
  int exclude_shape = -1;  ///< collection shape left out of the results (−1: none)
};

/// One shape of a multi-relation query with its eq. 4.13 distance.
struct ShapeFit {
  int shape = -1;
  double distance = 0.0;
};

/// One edge of a single-relation query with its eq. 4.10 distance.
struct EdgeFit {
  int shape = -1;          ///< collection shape
  int edge = -1;           ///< adjacency edge in that shape's graph
  int relation_edge = -1;  ///< row in Relation::edges / scores
  double distance = 0.0;
};

/// What one shape (or a session shape) has of one relation: the sum of its edges' parameters and
/// their number |A^i_lk|.
struct RelationTally {
  Eigen::VectorXd sum;  ///< num_params values (empty or zero when count = 0)
  int count = 0;
};

/// Per-shape vectors of eq. 4.11–4.12, stored flat for a cache-friendly scan.
///
/// Every relation with parameters or a varying edge count is one block of the row:
/// [ȳ^i_lk (num_params values), u^i_lk], with u = (|A^i_lk| − A_min)/(A_max − A_min) (0 when
/// A_max = A_min), so that z = ω·u (eq. 4.12) and ω can change per query. A shape without the
/// relation gets the midpoint (y_max + y_min)/2 of the relation's score range: eq. 4.11 prints
/// (y_max − y_min)/2, evidently a typo (that is half the range's width, not a point inside it).
/// Relations with neither parameters nor a varying count contribute 0 to eq. 4.13 and are left out.
///
/// eq. 4.13 sums per-relation Euclidean norms, so the query is an exact flat scan with partial
/// sums and early exit against the current k-th best (not a k-d tree over the concatenation,
/// which would minimise one norm instead of the sum).
class BestFitIndex {
 public:
  struct Block {
    int relation = -1;   ///< index into the relations the index was built from
    int offset = 0;      ///< first column of the block in a row
    int num_params = 0;  ///< parameters in the block; the count term u follows them
  };

  BestFitIndex() = default;
  /// Build the rows of every shape of `analysis` from its relations' scores (eq. 4.11–4.12).
  explicit BestFitIndex(const CollectionAnalysis& analysis);
  /// An index over given rows (`data` is #rows by dimension(blocks), row-major), e.g. synthetic
  /// collections for benchmarks. `relations` supplies midpoints and count ranges for encode().
  BestFitIndex(std::vector<Block> blocks, std::vector<double> data,
               std::vector<Relation> relations_for_encoding = {});

  int num_shapes() const { return n_; }
  int dimension() const { return dim_; }
  const std::vector<Block>& blocks() const { return blocks_; }
  /// Row of shape i (dimension() values).
  const double* row(int i) const { return data_.data() + static_cast<size_t>(i) * dim_; }

  /// The row (query vector) of a shape with the given per-relation tallies, indexed like the
  /// relations the index was built from (eq. 4.11–4.12 with ω factored out).
  std::vector<double> encode(const std::vector<RelationTally>& tallies) const;

  /// The k shapes minimising eq. 4.13 against `query` (dimension() values), ascending by
  /// (distance, shape index); `exclude_shape` is skipped. Exact: equals a brute-force search.
  std::vector<ShapeFit> nearest(const double* query, double omega, int k,
                                int exclude_shape = -1) const;

 private:
  std::vector<Block> blocks_;
  std::vector<double> data_;
  std::vector<Eigen::VectorXd> midpoint_;   ///< per relation
  std::vector<int> count_min_, count_max_;  ///< per relation
  std::vector<int> block_of_relation_;      ///< −1 when the relation has no block
  int dim_ = 0;
  int n_ = 0;
};

/// The tallies of collection shape `shape` (one per relation of `analysis`).
std::vector<RelationTally> shape_tallies(const CollectionAnalysis& analysis, int shape);

/// The k edges of `relation` whose scores are closest to `y` (eq. 4.10), ascending by
/// (distance, row); edges of `exclude_shape` are skipped. Flat scan over Relation::scores.
/// @throws UsageError when y has not num_params values or the relation has no parameters.
std::vector<EdgeFit> nearest_edges(const Relation& relation, const Eigen::VectorXd& y, int k,
                                   int exclude_shape = -1);

}  // namespace partsynth

#pragma once
/// The k nearest neighbours of every segment of a collection under the exact segment distance
/// (eq. 4.2, or the structural distance), the sparse graph on which segment clustering (thesis
/// §4.2.3) builds its affinity. The thesis's affinity (eq. 4.3) is dense over all n segments of the
/// collection — O(n²) memory and, with a dense eigen-solve, O(n³) time: at 2,000 shapes (16,000
/// segments) it does not finish. Keeping each segment's k nearest neighbours (k ≈ 30) loses only
/// affinities that the local-scaling kernel makes negligible anyway (a pair beyond the 30th
/// neighbour has exp(−d²/σ_iσ_j) < e^{−4} when σ is the 7th neighbour's distance).
///
/// The search is near-linear: every segment has a Euclidean embedding whose distances follow the
/// exact ones (for histograms the Hellinger embedding √h, since ‖√a − √b‖² = 2 − 2·BC(a, b) and
/// d_B = −ln BC), reduced by PCA to a few dimensions; a k-d tree (nanoflann) over the reduced
/// embedding proposes `candidates` per segment and the exact distance — evaluated only for those
/// pairs — ranks them. n·candidates exact distances instead of n²/2.
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace partsynth {

struct Neighbor {
  int node = 0;
  double distance = 0;
};

/// Per node its nearest other nodes, ascending by exact distance (ties by index).
struct NeighborGraph {
  std::vector<std::vector<Neighbor>> neighbors;
  int size() const { return static_cast<int>(neighbors.size()); }
};

struct NeighborSearchOptions {
  int neighbors = 30;       ///< kept per node
  int candidates = 90;      ///< proposed per node by the k-d tree (>= neighbors)
  int embedding_dims = 10;  ///< PCA dimensions of the candidate search
};

/// Exact distance of two nodes (symmetric, >= 0, finite). Called concurrently.
using NodeDistance = std::function<double(int, int)>;

/// The neighbour graph of the n rows of `embedding` under `distance`. When n − 1 <= candidates
/// every pair is evaluated (the result is then exact); otherwise candidates come from the PCA-
/// reduced embedding. Deterministic; parallel over nodes (TBB).
/// @throws PreconditionError when neighbors < 1 or candidates < neighbors or embedding_dims < 1.
NeighborGraph nearest_neighbors(const Eigen::MatrixXd& embedding, const NodeDistance& distance,
                                const NeighborSearchOptions& options = {});

/// The rows of `X` projected onto their `dims` principal axes (centred; all columns when
/// dims >= X.cols()). Cost O(n·d²) for an n × d matrix.
Eigen::MatrixXd principal_projection(const Eigen::MatrixXd& X, int dims);

}  // namespace partsynth

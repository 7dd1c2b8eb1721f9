#pragma once
/// Agreement between two labelings of the same segments, and the choice of the labeling that
/// agrees most with the others (the medoid of a set of clusterings; "consensus clustering" in
/// the sense of Strehl & Ghosh 2002, restricted to picking one of the candidates).
///
/// Segment clustering (thesis §4.2.3) labels a large collection from the spectral clustering of
/// a landmark subset of its shapes (landmark_segments.h). Which shapes form that subset can
/// decide the result: on 10,000 built-in sample chairs, the clustering of every 10th shape
/// labels the collection 58.5 % right, that of the first 1,000 shapes 89.1 %, with the same
/// features (docs/BENCHMARKS.md, issue 14). A labeling that the other landmark subsets do not
/// reproduce is an artifact of its subset; the one the others agree with most is kept.
#include <vector>

#include <Eigen/Core>

namespace partsynth {

/// The weighted share of nodes on which labelings `a` and `b` (labels >= 0, same length) agree
/// under the one-to-one matching of their labels that maximizes it (Hungarian algorithm):
/// Σ_i w_i [π(a_i) = b_i] / Σ_i w_i, in [0, 1]; 1 when they are equal up to renaming.
/// @param weights  one per node, >= 0 (e.g. a segment's share of its shape's area), not all 0
/// @throws PreconditionError on mismatched sizes, negative labels or weights, or zero total.
double labeling_agreement(const Eigen::VectorXi& a, const Eigen::VectorXi& b,
                          const Eigen::VectorXd& weights);

/// The index of the labeling with the largest summed agreement with all the others (ties to the
/// smaller index; 0 for a single labeling).
/// @throws PreconditionError when `labelings` is empty, or as labeling_agreement.
int most_agreeing_labeling(const std::vector<Eigen::VectorXi>& labelings,
                           const Eigen::VectorXd& weights);

}  // namespace partsynth

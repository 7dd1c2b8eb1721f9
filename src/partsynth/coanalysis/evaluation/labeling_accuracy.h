#pragma once
/// Labeling accuracy of a co-segmentation against ground truth (the COSEG measure of Sidi et al.
/// 2011 / Wang et al. 2012): the area-weighted fraction of faces with the right label after the
/// best one-to-one matching of predicted to true labels over the whole collection.
#include <vector>

#include <Eigen/Core>

namespace partsynth {

struct LabelingAccuracy {
  std::vector<double> per_shape;  ///< area fraction of correctly labeled faces, per shape
  /// Mean of per_shape: every shape counts equally, whatever its size or scale (each shape's
  /// area is normalized to 1 before matching, so the matching maximizes this same mean).
  double overall = 0;
  std::vector<int> matching;  ///< per predicted label its true label, or -1 (unmatched)
};

/// @param areas      per shape: face areas (#F, >= 0)
/// @param predicted  per shape: predicted label >= 0 per face (-1: unlabeled, always wrong)
/// @param truth      per shape: true label >= 0 per face, consistent across the collection
///                   (-1: not evaluated; a shape whose faces are all -1 or of zero area scores 1)
/// Labels are matched once for the collection with the Hungarian algorithm maximizing the
/// overall accuracy; extra predicted labels (more clusters than true labels) stay unmatched.
/// @throws PreconditionError on mismatched sizes or labels below -1.
LabelingAccuracy labeling_accuracy(const std::vector<Eigen::VectorXd>& areas,
                                   const std::vector<std::vector<int>>& predicted,
                                   const std::vector<std::vector<int>>& truth);

}  // namespace partsynth

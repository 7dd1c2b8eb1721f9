#pragma once
/// The statistical model of the label refinement (after Sidi et al. 2011 / Meng et al. 2013):
/// per label, per feature an area-weighted histogram of the face feature values, smoothed by a
/// Gaussian kernel over the bins (a kernel density estimate on the bin grid), combined as a
/// weighted naive-Bayes likelihood with the labels' area fractions as prior.
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/clustering/feature_bins.h"

namespace partsynth {

struct LabelModelOptions {
  FeatureBinningOptions binning{24, 0.01};
  /// Pseudo-count c added to every normalized bin before renormalizing: P(bin | label) lies in
  /// [c, 1 + c] / (1 + bins·c), so one feature's evidence for a label over another is capped at
  /// a likelihood ratio of (1 + c)/c (21 : 1 at 0.05). The cap keeps a single feature from
  /// vetoing the others: with c = 0.001 the distance from the base alone labels the seat of a
  /// stool (the shape's top) as "back" whatever its normals say. 0.05 is tuned on the COSEG
  /// chairs (0.04–0.06 gave 0.95–0.96 with refinement with an earlier SDF, 0.91–0.95 with the
  /// current one; 0.001 gives 0.88; docs/BENCHMARKS.md "Co-analysis").
  double pseudo_count = 0.05;
  /// Standard deviation, in bins, of the Gaussian kernel that smooths each label's normalized
  /// histogram of a continuous column (categorical columns stay raw; 0 = no smoothing): bin i
  /// becomes the kernel-weighted mean of the bins around it (kernel cut at the range ends), the
  /// row is renormalized, then the pseudo-count applies. The raw histogram of a label is mostly
  /// its ~23 shapes' few parts, so a face whose value falls between them gets the floor for
  /// every label, and the refinement swung with each parameter (0.80–0.95 over neighbouring
  /// settings on the COSEG chairs). σ = 2 of 24 bins (1/12 of the clipped range) gives a
  /// plateau there: 0.94–0.966 over normal weight 1.75–2.5 × pseudo-count 0.02–0.08 at λ = 10
  /// (docs/BENCHMARKS.md "Co-analysis"). σ = 3 is as flat on the chairs but blurs the built-in
  /// sample chairs' few distinct values: their refinement then relabels 56 % of the faces for
  /// the worse. The same σ for every label keeps their likelihoods comparable (per-label
  /// Silverman bandwidths: 0.63–0.81 on the chairs).
  double kernel_bins = 2.0;
  /// Exponent per feature column (empty = all 1; 0 ignores the feature). Meng et al. weight
  /// extrinsic features higher in refinement than in clustering.
  std::vector<double> feature_weights;
};

struct LabelFeatureModel {
  FeatureBinning binning;
  std::vector<Eigen::MatrixXd> log_p;  ///< per feature: #labels × bins, log P(bin | label)
  Eigen::VectorXd log_prior;           ///< #labels, log of the label's area fraction (floored)
  std::vector<double> weights;         ///< per feature exponent
  int num_labels() const { return static_cast<int>(log_prior.size()); }
};

/// Fit the model to the current labels of the whole collection. A label no face carries gets
/// uniform feature histograms and a prior of pseudo_count (it can still be chosen, rarely).
/// @param labels  per shape, a label in [0, num_labels) per face
/// @throws PreconditionError on mismatched sizes, labels out of range, bad options.
LabelFeatureModel fit_label_model(const std::vector<FaceFeatures>& features,
                                  const std::vector<Eigen::VectorXd>& areas,
                                  const std::vector<std::vector<int>>& labels, int num_labels,
                                  const LabelModelOptions& options = {});

/// −log P(label | features) of every face of one shape (#F × #labels, finite, >= 0): the
/// posterior of the model, normalized per face over the labels.
Eigen::MatrixXd label_costs(const LabelFeatureModel& model, const FaceFeatures& features);

}  // namespace partsynth

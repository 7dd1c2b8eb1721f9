// Tested by tests/coanalysis/clustering/refine_labels_test.cpp (the fitted model's probabilities).
#include "partsynth/coanalysis/refinement/label_feature_model.h"

#include <cmath>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

/// B × B matrix whose column i holds the Gaussian weights (σ = sigma bins) of every bin j
/// around bin i, divided by their sum: (h · K)_i = the kernel-weighted mean of h around i.
/// Empty when sigma is 0.
Eigen::MatrixXd smoothing_kernel(int bins, double sigma) {
  if (!(sigma > 0)) return {};
  Eigen::MatrixXd K(bins, bins);
  for (int i = 0; i < bins; ++i) {
    for (int j = 0; j < bins; ++j) {
      const double d = (i - j) / sigma;
      K(j, i) = std::exp(-0.5 * d * d);
    }
    K.col(i) /= K.col(i).sum();
  }
  return K;
}

}  // namespace

LabelFeatureModel fit_label_model(const std::vector<FaceFeatures>& features,
                                  const std::vector<Eigen::VectorXd>& areas,
                                  const std::vector<std::vector<int>>& labels, int num_labels,
                                  const LabelModelOptions& options) {
  if (num_labels < 1) throw PreconditionError("refinement: at least one label is required");
  if (!(options.pseudo_count > 0)) throw PreconditionError("refinement: pseudo count must be > 0");
  if (!(options.kernel_bins >= 0) || !std::isfinite(options.kernel_bins))
    throw PreconditionError("refinement: kernel width must be finite and >= 0 bins");
  if (features.size() != labels.size() || areas.size() != labels.size())
    throw PreconditionError("refinement: features, areas and labels must cover the same shapes");
  LabelFeatureModel m;
  m.binning = make_feature_binning(features, options.binning);
  const int nc = m.binning.num_columns();
  m.weights = options.feature_weights.empty() ? std::vector<double>(static_cast<size_t>(nc), 1.0)
                                              : options.feature_weights;
  if (static_cast<int>(m.weights.size()) != nc)
    throw PreconditionError("refinement: " + std::to_string(m.weights.size()) +
                            " feature weights for " + std::to_string(nc) + " features");
  for (double w : m.weights)
    if (!(w >= 0) || !std::isfinite(w))
      throw PreconditionError("refinement: feature weights must be finite and >= 0");
  std::vector<Eigen::MatrixXd> hist(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c)
    hist[static_cast<size_t>(c)] =
        Eigen::MatrixXd::Zero(num_labels, m.binning.bins[static_cast<size_t>(c)]);
  Eigen::VectorXd label_area = Eigen::VectorXd::Zero(num_labels);
  for (size_t s = 0; s < features.size(); ++s) {
    const int nf = features[s].num_faces();
    if (static_cast<int>(labels[s].size()) != nf || areas[s].size() != nf)
      throw PreconditionError("refinement: shape " + std::to_string(s) + ": " +
                              std::to_string(labels[s].size()) + " labels, " +
                              std::to_string(areas[s].size()) + " areas for " + std::to_string(nf) +
                              " feature rows");
    for (int f = 0; f < nf; ++f) {
      const int l = labels[s][static_cast<size_t>(f)];
      if (l < 0 || l >= num_labels)
        throw PreconditionError("refinement: shape " + std::to_string(s) + ": face " +
                                std::to_string(f) + " has label " + std::to_string(l) +
                                " outside [0, " + std::to_string(num_labels) + ")");
      const double a = areas[s][f] > 0 ? areas[s][f] : 0.0;
      label_area[l] += a;
      for (int c = 0; c < nc; ++c)
        hist[static_cast<size_t>(c)](l, m.binning.bin(c, features[s].values(f, c))) += a;
    }
  }
  const double total = label_area.sum();
  m.log_prior.resize(num_labels);
  for (int l = 0; l < num_labels; ++l)
    m.log_prior[l] = std::log(
        std::max(total > 0 ? label_area[l] / total : 1.0 / num_labels, options.pseudo_count));
  m.log_p.resize(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    Eigen::MatrixXd& H = hist[static_cast<size_t>(c)];
    const Eigen::MatrixXd K = smoothing_kernel(static_cast<int>(H.cols()), options.kernel_bins);
    const double nb = static_cast<double>(H.cols());
    for (int l = 0; l < num_labels; ++l) {
      const double sum = H.row(l).sum();
      if (sum > 0)
        H.row(l) /= sum;
      else
        H.row(l).setConstant(1.0 / nb);
      if (K.size() > 0 && m.binning.categories[static_cast<size_t>(c)] == 0) {
        const Eigen::RowVectorXd smoothed = H.row(l) * K;
        H.row(l) = smoothed / smoothed.sum();
      }
      H.row(l) = (H.row(l).array() + options.pseudo_count) / (1.0 + options.pseudo_count * nb);
    }
    m.log_p[static_cast<size_t>(c)] = H.array().log().matrix();
  }
  return m;
}

Eigen::MatrixXd label_costs(const LabelFeatureModel& m, const FaceFeatures& features) {
  const int nf = features.num_faces(), L = m.num_labels();
  if (features.num_features() != m.binning.num_columns())
    throw PreconditionError("refinement: features have " + std::to_string(features.num_features()) +
                            " columns, the model " + std::to_string(m.binning.num_columns()));
  Eigen::MatrixXd cost(nf, L);
  Eigen::VectorXd lp(L);
  for (int f = 0; f < nf; ++f) {
    lp = m.log_prior;
    for (int c = 0; c < m.binning.num_columns(); ++c) {
      const double w = m.weights[static_cast<size_t>(c)];
      if (w == 0) continue;
      lp += w * m.log_p[static_cast<size_t>(c)].col(m.binning.bin(c, features.values(f, c)));
    }
    const double mx = lp.maxCoeff();
    const double lse = mx + std::log((lp.array() - mx).exp().sum());
    cost.row(f) = (lse - lp.array()).max(0.0).matrix().transpose();
  }
  return cost;
}

}  // namespace partsynth

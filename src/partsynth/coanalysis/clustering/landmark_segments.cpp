#include "partsynth/coanalysis/clustering/landmark_segments.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nanoflann.hpp>
#include <string>

#include "partsynth/core/error.h"

namespace partsynth {

std::vector<int> landmark_shapes(int num_shapes, int max_shapes, int subset, int subsets) {
  if (subsets < 1 || subset < 0 || subset >= subsets)
    throw PreconditionError("landmark shapes: subset " + std::to_string(subset) + " of " +
                            std::to_string(subsets));
  std::vector<int> out;
  if (max_shapes <= 0 || num_shapes <= max_shapes) {
    for (int s = 0; s < num_shapes; ++s) out.push_back(s);
    return out;
  }
  const long denominator = static_cast<long>(max_shapes) * subsets;
  for (long j = 0; j < max_shapes; ++j)
    out.push_back(static_cast<int>((j * subsets + subset) * num_shapes / denominator));
  return out;
}

Eigen::VectorXi vote_from_landmarks(const Eigen::MatrixXd& embedding, const NodeDistance& distance,
                                    const std::vector<int>& landmarks,
                                    const Eigen::VectorXi& landmark_labels, int voters,
                                    const NeighborSearchOptions& search) {
  if (landmarks.empty()) throw PreconditionError("landmark vote: no landmarks");
  if (static_cast<Eigen::Index>(landmarks.size()) != landmark_labels.size())
    throw PreconditionError("landmark vote: " + std::to_string(landmarks.size()) + " landmarks, " +
                            std::to_string(landmark_labels.size()) + " labels");
  if (voters < 1) throw PreconditionError("landmark vote: voters must be >= 1");
  const int n = static_cast<int>(embedding.rows());
  const Eigen::MatrixXd Y = principal_projection(embedding, search.embedding_dims);
  Eigen::MatrixXd L(static_cast<Eigen::Index>(landmarks.size()), Y.cols());
  for (size_t j = 0; j < landmarks.size(); ++j)
    L.row(static_cast<Eigen::Index>(j)) = Y.row(landmarks[j]);
  using Tree = nanoflann::KDTreeEigenMatrixAdaptor<Eigen::MatrixXd, -1>;
  const Tree tree(static_cast<size_t>(L.cols()), std::cref(L), 16);
  const size_t want =
      std::min(landmarks.size(), static_cast<size_t>(std::max(search.candidates, voters)));
  Eigen::VectorXi out = Eigen::VectorXi::Constant(n, -1);
  for (size_t j = 0; j < landmarks.size(); ++j)
    out[landmarks[j]] = landmark_labels[static_cast<Eigen::Index>(j)];
  tbb::parallel_for(0, n, [&](int i) {
    if (out[i] >= 0 && std::binary_search(landmarks.begin(), landmarks.end(), i)) return;
    std::vector<Eigen::Index> idx(want);
    std::vector<double> d2(want);
    const Eigen::VectorXd q = Y.row(i).transpose();
    tree.query(q.data(), want, idx.data(), d2.data());  // want <= landmarks: always `want`
    std::vector<std::pair<double, int>> near;           // (exact distance, landmark slot)
    near.reserve(want);
    for (size_t c = 0; c < want; ++c) {
      const int slot = static_cast<int>(idx[c]);
      near.push_back({distance(i, landmarks[static_cast<size_t>(slot)]), slot});
    }
    const size_t keep = std::min(near.size(), static_cast<size_t>(voters));
    std::partial_sort(near.begin(), near.begin() + static_cast<long>(keep), near.end());
    const double scale = keep > 0 ? near[keep - 1].first : 0.0;
    std::map<int, double> votes;
    for (size_t c = 0; c < keep; ++c) {
      const double r = scale > 0 ? near[c].first / scale : 0.0;
      votes[landmark_labels[near[c].second]] += std::exp(-r * r);
    }
    int best = landmark_labels[near.front().second];
    double best_w = -1;
    for (const auto& [label, w] : votes)  // ascending labels: ties go to the smaller
      if (w > best_w) best_w = w, best = label;
    out[i] = best;
  });
  return out;
}

}  // namespace partsynth

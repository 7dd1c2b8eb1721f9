// Tested by tests/coanalysis/features/invariance_test.cpp (the histograms are invariant to rigid
// motion and scale).
#include "partsynth/coanalysis/features/shape_context.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/parallel_for.h>

#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {

Eigen::MatrixXf shape_context_histograms(const Mesh& mesh, const GeodesicSamples& samples,
                                         int distance_bins, int angle_bins) {
  const int nf = mesh.num_faces();
  const int nd = std::max(1, distance_bins), na = std::max(1, angle_bins);
  Eigen::MatrixXf H = Eigen::MatrixXf::Zero(nf, nd * na);
  const int S = static_cast<int>(samples.sources.size());
  if (S == 0 || nf == 0) return H;
  const double dmax = samples.distances.maxCoeff();
  const double inv_d = dmax > 0 && std::isfinite(dmax) ? 1.0 / dmax : 0.0;
  const Eigen::MatrixXd N = face_normals(mesh.V, mesh.F);
  const Eigen::MatrixXd C = face_centroids(mesh.V, mesh.F);
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 256), [&](const tbb::blocked_range<int>& r) {
    for (int f = r.begin(); f < r.end(); ++f) {
      const Eigen::Vector3d n = N.row(f), c = C.row(f);
      const int a = mesh.F(f, 0), b = mesh.F(f, 1), e = mesh.F(f, 2);
      for (int s = 0; s < S; ++s) {
        const double d =
            (samples.distances(s, a) + samples.distances(s, b) + samples.distances(s, e)) / 3.0 *
            inv_d;
        const Eigen::Vector3d to = mesh.V.row(samples.sources[s]).transpose() - c;
        const double len = to.norm();
        const double cosang =
            len > 0 && n.squaredNorm() > 0.5 ? std::clamp(n.dot(to) / len, -1.0, 1.0) : 0.0;
        const double ang = std::acos(cosang);
        // Soft (bilinear) binning between bin centers: the histogram is continuous in d and
        // the angle, so samples on a bin edge (e.g. coplanar ones at exactly π/2) are stable.
        const double td = std::clamp(d * nd - 0.5, 0.0, nd - 1.0);
        const double ta = std::clamp(ang / std::numbers::pi * na - 0.5, 0.0, na - 1.0);
        const int i0 = std::min(static_cast<int>(td), nd - 1),
                  j0 = std::min(static_cast<int>(ta), na - 1);
        const int i1 = std::min(i0 + 1, nd - 1), j1 = std::min(j0 + 1, na - 1);
        const double fi = td - i0, fj = ta - j0, w = samples.weights[s];
        H(f, i0 * na + j0) += static_cast<float>(w * (1 - fi) * (1 - fj));
        H(f, i0 * na + j1) += static_cast<float>(w * (1 - fi) * fj);
        H(f, i1 * na + j0) += static_cast<float>(w * fi * (1 - fj));
        H(f, i1 * na + j1) += static_cast<float>(w * fi * fj);
      }
    }
  });
  return H;
}

Eigen::VectorXi assign_shape_context(const Eigen::MatrixXf& H, const Eigen::MatrixXd& centers) {
  Eigen::VectorXi a = Eigen::VectorXi::Zero(H.rows());
  if (centers.rows() == 0) return a;
  const Eigen::MatrixXf Cf = centers.cast<float>();
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, H.rows(), 1024),
                    [&](const tbb::blocked_range<Eigen::Index>& r) {
                      for (Eigen::Index i = r.begin(); i < r.end(); ++i) {
                        Eigen::Index best;
                        (Cf.rowwise() - H.row(i)).rowwise().squaredNorm().minCoeff(&best);
                        a[i] = static_cast<int>(best);
                      }
                    });
  return a;
}

}  // namespace partsynth

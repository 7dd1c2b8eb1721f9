#include "partsynth/coanalysis/features/sdf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <embree3/rtcore.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include "partsynth/core/error.h"
#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {
namespace {

/// The cone's ray directions in a local frame (axis = +z) with their weights 1/angle.
struct ConeSample {
  double x, y, z, weight;
};

std::vector<ConeSample> cone_samples(const SdfOptions& o) {
  const int n = std::max(1, o.rays);
  const double half = std::clamp(o.cone_degrees, 1e-3, 179.0) * std::numbers::pi / 360.0;
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<ConeSample> s;
  for (int i = 0; i < n; ++i) {
    const double R = std::sqrt((i + 0.5) / n), Q = i * golden;
    Eigen::Vector3d d(std::sin(half) * R * std::cos(Q), std::sin(half) * R * std::sin(Q),
                      std::cos(half));
    d.normalize();
    const double angle = std::acos(std::clamp(d.z(), -1.0, 1.0));
    // Inverse angle (thesis §3.1.1), or CGAL's Gaussian in the disk radius (σ = 1/3).
    s.push_back({d.x(), d.y(), d.z(),
                 o.gaussian_weights ? std::exp(-0.5 * 9 * R * R) : 1.0 / std::max(angle, 1e-3)});
  }
  return s;
}

/// Weighted mean of the ray lengths within one standard deviation of their median (SSCO08).
double robust_mean(std::vector<std::pair<double, double>>& rays) {
  const size_t n = rays.size();
  if (n == 1) return rays[0].first;
  std::sort(rays.begin(), rays.end());
  const double median =
      n % 2 ? rays[n / 2].first : 0.5 * (rays[n / 2 - 1].first + rays[n / 2].first);
  double mean = 0;
  for (const auto& r : rays) mean += r.first;
  mean /= double(n);
  double var = 0;
  for (const auto& r : rays) var += (r.first - mean) * (r.first - mean);
  const double sd = std::sqrt(var / double(n));
  double sw = 0, sd_w = 0;
  for (const auto& r : rays)
    if (std::abs(r.first - median) <= sd + 1e-12 * std::abs(median)) sw += r.second, sd_w += r.first * r.second;
  return sw > 0 ? sd_w / sw : median;
}

struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~EmbreeScene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

/// Bilateral filter over edge-neighbour rings (SSCO08's smoothing; parameters as CGAL's
/// postprocess): window w = ⌊√(#F/2000)⌋ + 1 rings, spatial weight Gaussian in the ring index
/// (σ = w/2), range weight Gaussian in the value difference (σ = 1.5 × the RMS difference to
/// the window's values).
Eigen::VectorXd bilateral_smooth(const Eigen::VectorXd& s, const Eigen::MatrixXi& adj) {
  const int nf = static_cast<int>(s.size());
  const int window = static_cast<int>(std::sqrt(nf / 2000.0)) + 1;
  const double sigma_s = window / 2.0;
  Eigen::VectorXd out(nf);
  std::vector<double> spatial(static_cast<size_t>(window) + 1);
  for (int l = 0; l <= window; ++l) spatial[l] = std::exp(-0.5 * (l / sigma_s) * (l / sigma_s));
  // Per-thread "last visited by face" stamps: a window's faces are gathered without a set.
  tbb::enumerable_thread_specific<std::vector<int>> stamps(
      [nf] { return std::vector<int>(static_cast<size_t>(nf), -1); });
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 256), [&](const tbb::blocked_range<int>& r) {
    std::vector<int>& seen = stamps.local();
    std::vector<std::pair<int, int>> ring;  // (face, level)
    for (int f = r.begin(); f < r.end(); ++f) {
      ring.assign(1, {f, 0});
      seen[f] = f;
      for (size_t i = 0; i < ring.size(); ++i) {
        const auto [g, level] = ring[i];
        if (level >= window) continue;
        for (int k = 0; k < 3; ++k) {
          const int h = adj(g, k);
          if (h < 0 || seen[h] == f) continue;
          seen[h] = f;
          ring.emplace_back(h, level + 1);
        }
      }
      double dev = 0;
      for (const auto& [g, level] : ring) dev += (s[g] - s[f]) * (s[g] - s[f]);
      dev = std::sqrt(dev / double(ring.size()));
      if (dev == 0) {
        out[f] = s[f];
        continue;
      }
      const double sigma_r = 1.5 * dev;
      double sum = 0, wsum = 0;
      for (const auto& [g, level] : ring) {
        const double w = spatial[level] * std::exp(-0.5 * ((s[g] - s[f]) / sigma_r) * ((s[g] - s[f]) / sigma_r));
        sum += w * s[g], wsum += w;
      }
      out[f] = wsum > 0 ? sum / wsum : s[f];
    }
  });
  return out;
}

}  // namespace

Eigen::VectorXd raw_shape_diameter(const Mesh& mesh, const SdfOptions& options,
                                   Eigen::VectorXi* hit) {
  const int nf = mesh.num_faces(), nv = mesh.num_vertices();
  Eigen::VectorXd sdf = Eigen::VectorXd::Zero(nf);
  Eigen::VectorXi ok = Eigen::VectorXi::Zero(nf);
  if (nf == 0) {
    if (hit) *hit = ok;
    return sdf;
  }
  const Eigen::MatrixXd N = face_normals(mesh.V, mesh.F);
  const Eigen::MatrixXd C = face_centroids(mesh.V, mesh.F);
  const Eigen::RowVector3d center = 0.5 * (mesh.V.colwise().minCoeff() + mesh.V.colwise().maxCoeff());
  const double diag = bounding_box_diagonal(mesh.V);
  if (!(diag > 0)) {
    if (hit) *hit = ok;
    return sdf;
  }

  EmbreeScene es;
  es.device = rtcNewDevice(nullptr);
  if (!es.device) throw Error("Embree: cannot create a device");
  es.scene = rtcNewScene(es.device);
  rtcSetSceneBuildQuality(es.scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geom = rtcNewGeometry(es.device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                         RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                         static_cast<size_t>(nv)));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0,
                                                            RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                            static_cast<size_t>(nf)));
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) vb[3 * v + k] = static_cast<float>(mesh.V(v, k) - center[k]);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ib[3 * f + k] = static_cast<unsigned>(mesh.F(f, k));
  rtcCommitGeometry(geom);
  rtcAttachGeometry(es.scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(es.scene);

  const std::vector<ConeSample> cone = cone_samples(options);
  const float tnear = static_cast<float>(1e-7 * diag);
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 64), [&](const tbb::blocked_range<int>& range) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    std::vector<std::pair<double, double>> rays;
    rays.reserve(cone.size());
    for (int f = range.begin(); f < range.end(); ++f) {
      const Eigen::Vector3d n = N.row(f);
      if (n.squaredNorm() < 0.5) continue;  // zero-area face: no normal
      const Eigen::Vector3d axis = -n;
      // Cone frame from the face's first edge: rotating the mesh rotates the rays with it.
      Eigen::Vector3d u = (mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0))).transpose();
      u -= u.dot(axis) * axis;
      u = u.squaredNorm() > 0 ? u.normalized() : axis.unitOrthogonal();
      const Eigen::Vector3d w = axis.cross(u);
      const Eigen::Vector3d o = C.row(f) - center;
      rays.clear();
      for (const ConeSample& s : cone) {
        const Eigen::Vector3d d = s.x * u + s.y * w + s.z * axis;
        RTCRayHit rh;
        rh.ray.org_x = static_cast<float>(o.x());
        rh.ray.org_y = static_cast<float>(o.y());
        rh.ray.org_z = static_cast<float>(o.z());
        rh.ray.dir_x = static_cast<float>(d.x());
        rh.ray.dir_y = static_cast<float>(d.y());
        rh.ray.dir_z = static_cast<float>(d.z());
        rh.ray.tnear = tnear;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.time = 0;
        rh.ray.mask = 0xFFFFFFFFu;
        rh.ray.id = 0;
        rh.ray.flags = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(es.scene, &ctx, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
        const int g = static_cast<int>(rh.hit.primID);
        if (g == f || N.row(g).dot(d) <= 0) continue;  // self or "outside" hit
        rays.emplace_back(static_cast<double>(rh.ray.tfar), s.weight);
      }
      if (rays.empty()) continue;
      const double value = robust_mean(rays);
      if (std::isfinite(value)) sdf[f] = value, ok[f] = 1;
    }
  });
  if (hit) *hit = ok;
  return sdf;
}

Eigen::VectorXd sdf_feature(const Mesh& mesh, const SdfOptions& options) {
  Eigen::VectorXi ok;
  Eigen::VectorXd s = raw_shape_diameter(mesh, options, &ok);
  const int nf = mesh.num_faces();
  if (nf == 0) return s;
  std::vector<double> valid;
  for (int f = 0; f < nf; ++f)
    if (ok[f]) valid.push_back(s[f]);
  if (valid.empty()) return Eigen::VectorXd::Zero(nf);
  const Eigen::MatrixXi adj = face_adjacency(mesh.F);
  if (static_cast<int>(valid.size()) < nf) {
    // Fill from neighbours across edges, sweep by sweep outward from the faces with values.
    std::vector<int> todo;
    for (int f = 0; f < nf; ++f)
      if (!ok[f]) todo.push_back(f);
    std::vector<std::pair<int, double>> fill;
    while (!todo.empty()) {
      fill.clear();
      std::vector<int> rest;
      for (int f : todo) {
        double sum = 0;
        int cnt = 0;
        for (int k = 0; k < 3; ++k) {
          const int g = adj(f, k);
          if (g >= 0 && ok[g]) sum += s[g], ++cnt;
        }
        if (cnt)
          fill.emplace_back(f, sum / cnt);
        else
          rest.push_back(f);
      }
      if (fill.empty()) break;
      for (const auto& [f, x] : fill) s[f] = x, ok[f] = 1;
      todo.swap(rest);
    }
    std::nth_element(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2), valid.end());
    const double median = valid[valid.size() / 2];
    for (int f : todo) s[f] = median;
  }
  if (options.smooth) s = bilateral_smooth(s, adj);
  const double m = s.maxCoeff();
  if (m > 0 && std::isfinite(m)) s /= m;
  for (int f = 0; f < nf; ++f)
    if (!std::isfinite(s[f])) s[f] = 0;
  return s;
}

}  // namespace partsynth

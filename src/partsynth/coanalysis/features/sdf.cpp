#include "partsynth/coanalysis/features/sdf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

// Embree 3 (Debian 12) or 4 (Debian 13), as CMake found it (cmake/dependencies.cmake).
#if !defined(PARTSYNTH_EMBREE_MAJOR)
#error "PARTSYNTH_EMBREE_MAJOR (3 or 4) must be defined by the build"
#elif PARTSYNTH_EMBREE_MAJOR >= 4
#include <embree4/rtcore.h>
#else
#include <embree3/rtcore.h>
#endif
#include <tbb/enumerable_thread_specific.h>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define PARTSYNTH_SDF_HAS_MXCSR 1
#endif
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <Eigen/Geometry>

#include "partsynth/core/error.h"
#include "partsynth/core/held_fp_environment.h"
#include "partsynth/geometry/mesh_measures.h"

namespace partsynth {
namespace {

/// Median of v (reordered); the mean of the middle two for an even count.
double median_of(std::vector<double>& v) {
  const size_t n = v.size(), h = n / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(h), v.end());
  if (n % 2) return v[h];
  return 0.5 * (v[h] + *std::max_element(v.begin(), v.begin() + static_cast<long>(h)));
}

/// The process's one Embree device, created on first use (thread-safe static initialization)
/// and kept until exit: creating a device per call costs ~1 ms and spins up Embree's state
/// again. Scenes of the same device may be built and traced from several threads at once.
/// Deliberately never released (releasing at static destruction could race TBB's shutdown).
RTCDevice embree_device() {
  static const RTCDevice device = rtcNewDevice(nullptr);
  if (!device) throw Error("Embree: cannot create a device");
  return device;
}

/// Owns one scene of embree_device().
struct EmbreeScene {
  RTCScene scene = nullptr;
  ~EmbreeScene() {
    if (scene) rtcReleaseScene(scene);
  }
};

/// Closest-hit queries of one thread, over the API difference of Embree 3 and 4: Embree 3's
/// rtcIntersect1 takes an intersect context (rtcInitIntersectContext) before the ray; Embree 4
/// replaced it by optional intersect arguments after the ray (rtcInitIntersectArguments), with
/// the same defaults for a plain closest-hit query (incoherent rays, no filter callbacks).
class ClosestHit {
 public:
#if PARTSYNTH_EMBREE_MAJOR >= 4
  ClosestHit() { rtcInitIntersectArguments(&args_); }
  void operator()(RTCScene scene, RTCRayHit& rh) { rtcIntersect1(scene, &rh, &args_); }
#else
  ClosestHit() { rtcInitIntersectContext(&ctx_); }
  void operator()(RTCScene scene, RTCRayHit& rh) { rtcIntersect1(scene, &ctx_, &rh); }
#endif

 private:
#if PARTSYNTH_EMBREE_MAJOR >= 4
  RTCIntersectArguments args_;
#else
  RTCIntersectContext ctx_;
#endif
};

/// Sets flush-to-zero and denormals-are-zero for the current thread while alive (Embree's
/// advice for its traversal kernels) and restores the previous MXCSR afterwards, so TBB worker
/// threads running other tasks later are unaffected.
/// No-op where there is no MXCSR.
class FlushDenormals {
 public:
#ifdef PARTSYNTH_SDF_HAS_MXCSR
  FlushDenormals() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | 0x8040u); }
  ~FlushDenormals() { _mm_setcsr(saved_); }
#else
  FlushDenormals() = default;
#endif
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

#ifdef PARTSYNTH_SDF_HAS_MXCSR
 private:
  unsigned saved_;
#endif
};

/// The floating-point environment Embree runs in: held (no trap fires, the caller's mask and
/// flags are restored afterwards, core/held_fp_environment.h) on the calling thread, and the same
/// held settings for every TBB task run in context() — oneTBB sets a context's captured FP
/// settings on each worker for the time of its tasks, and nested contexts (Embree's own parallel
/// BVH build) inherit them. Embree computes with IEEE infinities by design (empty bounds, ray
/// reciprocals of zero direction components, tfar = ∞), which debug test runs would otherwise
/// trap (tests/support/fp_traps.cpp). It covers the scene build and the ray-casting loop (whose
/// own result is checked with isfinite); the smoothing and normalization keep the caller's traps.
class EmbreeFpEnvironment {
 public:
  EmbreeFpEnvironment()
      : context_(tbb::task_group_context::bound,
                 tbb::task_group_context::default_traits | tbb::task_group_context::fp_settings) {
    context_.capture_fp_settings();  // the held settings of this thread
  }
  EmbreeFpEnvironment(const EmbreeFpEnvironment&) = delete;
  EmbreeFpEnvironment& operator=(const EmbreeFpEnvironment&) = delete;
  tbb::task_group_context& context() { return context_; }

 private:
  HeldFpEnvironment held_;  // first: the context captures the held settings
  tbb::task_group_context context_;
};

/// Bilateral filter over edge-neighbour rings (SSCO08's smoothing; parameters as CGAL's
/// postprocess): window w = ⌊√(#F/2000)⌋ + 1 rings, spatial weight Gaussian in the ring index
/// (σ = w/2), range weight Gaussian in the value difference (σ = 1.5 × the RMS difference to
/// the window's values). The rings are gathered breadth-first over a row-major copy of the
/// adjacency (a face's 3 neighbours in one cache line), with the window's values and ring
/// levels in flat per-thread buffers; sums run in the same order as before, so the result is
/// unchanged to the last bit.
Eigen::VectorXd bilateral_smooth(const Eigen::VectorXd& s, const Eigen::MatrixXi& adj) {
  const int nf = static_cast<int>(s.size());
  const int window = static_cast<int>(std::sqrt(nf / 2000.0)) + 1;
  const double sigma_s = window / 2.0;
  Eigen::VectorXd out(nf);
  std::vector<double> spatial(static_cast<size_t>(window) + 1);
  for (int l = 0; l <= window; ++l) spatial[l] = std::exp(-0.5 * (l / sigma_s) * (l / sigma_s));
  std::vector<int> nbr(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) nbr[3 * static_cast<size_t>(f) + k] = adj(f, k);
  struct Scratch {
    std::vector<int> seen, face, level;  // "last visited by face" stamps; the ring, breadth-first
    std::vector<double> diff;            // s[g] − s[f] over the ring
  };
  tbb::enumerable_thread_specific<Scratch> scratch([nf] {
    return Scratch{std::vector<int>(static_cast<size_t>(nf), -1), {}, {}, {}};
  });
  tbb::parallel_for(tbb::blocked_range<int>(0, nf, 256), [&](const tbb::blocked_range<int>& r) {
    Scratch& sc = scratch.local();
    std::vector<int>& seen = sc.seen;
    for (int f = r.begin(); f < r.end(); ++f) {
      sc.face.assign(1, f);
      sc.level.assign(1, 0);
      seen[f] = f;
      for (size_t i = 0; i < sc.face.size(); ++i) {
        const int level = sc.level[i];
        if (level >= window) continue;
        const int* nb = &nbr[3 * static_cast<size_t>(sc.face[i])];
        for (int k = 0; k < 3; ++k) {
          const int h = nb[k];
          if (h < 0 || seen[h] == f) continue;
          seen[h] = f;
          sc.face.push_back(h);
          sc.level.push_back(level + 1);
        }
      }
      const size_t n = sc.face.size();
      const double sf = s[f];
      sc.diff.resize(n);
      double dev = 0;
      for (size_t i = 0; i < n; ++i) {
        const double d = s[sc.face[i]] - sf;
        sc.diff[i] = d;
        dev += d * d;
      }
      dev = std::sqrt(dev / double(n));
      if (dev == 0) {
        out[f] = sf;
        continue;
      }
      const double sigma_r = 1.5 * dev;
      double sum = 0, wsum = 0;
      for (size_t i = 0; i < n; ++i) {
        const double x = sc.diff[i] / sigma_r;
        const double w = spatial[static_cast<size_t>(sc.level[i])] * std::exp(-0.5 * x * x);
        sum += w * s[sc.face[i]], wsum += w;
      }
      out[f] = wsum > 0 ? sum / wsum : sf;
    }
  });
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> sdf_ray_directions(const SdfOptions& o) {
  const int n = std::max(1, o.rays);
  const double half = std::clamp(o.cone_degrees, 1e-3, 179.0) * std::numbers::pi / 360.0;
  const double tan_half = std::tan(half);
  // P(R) ∝ ∫₀^R r / θ(r) dr by the midpoint rule on a fine grid (the integrand is smooth and
  // bounded: r/θ(r) → 1/tan_half as r → 0), inverted by linear interpolation.
  constexpr int kGrid = 4096;
  std::vector<double> cdf(kGrid + 1, 0.0);
  for (int k = 1; k <= kGrid; ++k) {
    const double r = (k - 0.5) / kGrid;
    cdf[k] = cdf[k - 1] + r / std::atan(tan_half * r);
  }
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n * cdf[kGrid];
    const auto k = std::max<long>(1, std::lower_bound(cdf.begin(), cdf.end(), u) - cdf.begin());
    const double R =
        (static_cast<double>(k - 1) + (u - cdf[k - 1]) / (cdf[k] - cdf[k - 1])) / kGrid;
    const double Q = i * golden;
    dirs.push_back(
        Eigen::Vector3d(tan_half * R * std::cos(Q), tan_half * R * std::sin(Q), 1.0).normalized());
  }
  return dirs;
}

double sdf_ray_mean(const std::vector<double>& lengths) {
  const size_t n = lengths.size();
  if (n == 1) return lengths[0];
  std::vector<double> scratch = lengths;
  const double median = median_of(scratch);
  for (size_t i = 0; i < n; ++i) scratch[i] = std::abs(lengths[i] - median);
  const double limit = 1.5 * median_of(scratch);
  double sum = 0;
  int count = 0;
  for (const double l : lengths)
    if (std::abs(l - median) <= limit) sum += l, ++count;
  return count ? sum / count : median;
}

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
  const Eigen::RowVector3d center =
      0.5 * (mesh.V.colwise().minCoeff() + mesh.V.colwise().maxCoeff());
  const double diag = bounding_box_diagonal(mesh.V);
  if (!(diag > 0)) {
    if (hit) *hit = ok;
    return sdf;
  }

  EmbreeFpEnvironment embree_fp;  // until the last ray is cast
  const RTCDevice device = embree_device();
  EmbreeScene es;
  es.scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(es.scene, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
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
  // The BVH build runs on TBB tasks, bound to embree_fp's context by this task.
  tbb::parallel_for(
      0, 1, [&](int) { rtcCommitScene(es.scene); }, embree_fp.context());

  // Normals row by row (the hit test reads the hit face's normal: one cache line, not three).
  std::vector<double> normal(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) normal[3 * static_cast<size_t>(f) + k] = N(f, k);

  const std::vector<Eigen::Vector3d> cone = sdf_ray_directions(options);
  const float tnear = static_cast<float>(1e-7 * diag);
  // One ray at a time (rtcIntersect1): packets of a face's 16 rays (rtcIntersect16), and packets
  // or streams (rtcIntersect1M) of rays of nearby faces sorted by direction, were all measured
  // slower here — a cone of 120° is not coherent enough for packet traversal to pay.
  tbb::parallel_for(
      tbb::blocked_range<int>(0, nf, 64),
      [&](const tbb::blocked_range<int>& range) {
        const FlushDenormals ftz;
        ClosestHit intersect;
        std::vector<double> rays;
        rays.reserve(cone.size());
        for (int f = range.begin(); f < range.end(); ++f) {
          const double* nf_ = &normal[3 * static_cast<size_t>(f)];
          const Eigen::Vector3d n(nf_[0], nf_[1], nf_[2]);
          if (n.squaredNorm() < 0.5) continue;  // zero-area face: no normal
          const Eigen::Vector3d axis = -n;
          // Cone frame from the face's first edge: rotating the mesh rotates the rays with it.
          Eigen::Vector3d u = (mesh.V.row(mesh.F(f, 1)) - mesh.V.row(mesh.F(f, 0))).transpose();
          u -= u.dot(axis) * axis;
          u = u.squaredNorm() > 0 ? u.normalized() : axis.unitOrthogonal();
          const Eigen::Vector3d w = axis.cross(u);
          const float ox = static_cast<float>(C(f, 0) - center[0]);
          const float oy = static_cast<float>(C(f, 1) - center[1]);
          const float oz = static_cast<float>(C(f, 2) - center[2]);
          rays.clear();
          for (const Eigen::Vector3d& c : cone) {
            const Eigen::Vector3d d = c.x() * u + c.y() * w + c.z() * axis;
            RTCRayHit rh;
            rh.ray.org_x = ox, rh.ray.org_y = oy, rh.ray.org_z = oz;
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
            intersect(es.scene, rh);
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
            const int g = static_cast<int>(rh.hit.primID);
            const double* ng = &normal[3 * static_cast<size_t>(g)];
            // Self or "outside" hit (the hit face's normal against the ray): dropped.
            if (g == f || ng[0] * d.x() + ng[1] * d.y() + ng[2] * d.z() <= 0) continue;
            rays.push_back(static_cast<double>(rh.ray.tfar));
          }
          if (rays.empty()) continue;
          const double value = sdf_ray_mean(rays);
          if (std::isfinite(value)) sdf[f] = value, ok[f] = 1;
        }
      },
      embree_fp.context());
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
    std::nth_element(valid.begin(), valid.begin() + static_cast<long>(valid.size() / 2),
                     valid.end());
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

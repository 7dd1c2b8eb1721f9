#include "partsynth/coanalysis/features/compute_features.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include "partsynth/coanalysis/features/agd.h"
#include "partsynth/coanalysis/features/base_distance.h"
#include "partsynth/coanalysis/features/conformal_factor.h"
#include "partsynth/coanalysis/features/gaussian_curvature.h"
#include "partsynth/coanalysis/features/geodesic_graph.h"
#include "partsynth/coanalysis/features/normal_orientation.h"
#include "partsynth/coanalysis/features/sdf.h"
#include "partsynth/coanalysis/features/shape_context.h"
#include "partsynth/coanalysis/preparation/prepare_shape.h"
#include "partsynth/core/error.h"
#include "partsynth/geometry/kmeans.h"

namespace partsynth {
namespace {

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// "" when the mesh is valid, else the problem.
std::string mesh_problem(const Mesh& mesh) {
  if (mesh.V.rows() > 0 && mesh.V.cols() != 3) return "V must be #V by 3";
  if (mesh.F.rows() > 0 && mesh.F.cols() != 3) return "F must be #F by 3";
  if (!mesh.V.array().isFinite().all()) return "non-finite vertex coordinate";
  if (mesh.F.size() > 0 && (mesh.F.minCoeff() < 0 || mesh.F.maxCoeff() >= mesh.num_vertices()))
    return "face vertex index out of range";
  return "";
}

}  // namespace

double FeatureOptions::weight(const std::string& name) const {
  const auto it = weights.find(name);
  return it == weights.end() ? 1.0 : it->second;
}

std::vector<std::string> FeatureOptions::enabled_names() const {
  std::vector<std::string> out;
  for (const std::string& n : feature_names())
    if (enabled(n)) out.push_back(n);
  return out;
}

void FeatureOptions::validate() const {
  for (const auto& [name, w] : weights) {
    if (std::find(feature_names().begin(), feature_names().end(), name) == feature_names().end())
      throw UsageError("feature weights: unknown feature '" + name +
                       "' (expected agd, gc, cf, sdf, sc, normal, base)");
    if (!std::isfinite(w) || w < 0) throw UsageError("feature weights: " + name + " must be >= 0");
  }
  if (!up.array().isFinite().all() || !(up.norm() > 0))
    throw UsageError("features: up must be a non-zero vector");
  if (geodesic_samples < 1) throw UsageError("features: geodesic_samples must be >= 1");
  if (sdf_rays < 1) throw UsageError("features: sdf_rays must be >= 1");
  if (!(sdf_cone_degrees > 0 && sdf_cone_degrees < 180))
    throw PreconditionError("features: sdf_cone_degrees must be in (0, 180)");
  if (sc_distance_bins < 1 || sc_angle_bins < 1)
    throw PreconditionError("features: sc bins must be >= 1");
  if (sc_clusters < 1) throw UsageError("features: sc_clusters must be >= 1");
  if (sc_sample_rows < 1) throw PreconditionError("features: sc_sample_rows must be >= 1");
  if (!(base_height_fraction >= 0 && base_height_fraction <= 1))
    throw PreconditionError("features: base_height_fraction must be in [0, 1]");
}

std::string FeatureOptions::settings_key() const {
  std::ostringstream s;
  s << "features-v1";
  s << ";columns=";
  for (const std::string& n : enabled_names()) s << n << ",";
  const Eigen::Vector3d u = up.normalized();
  if (enabled("normal") || enabled("base"))
    s << ";up=" << num(u.x()) << "," << num(u.y()) << "," << num(u.z());
  if (enabled("agd") || enabled("sc")) s << ";geodesic_samples=" << geodesic_samples;
  if (enabled("sdf"))
    s << ";sdf_rays=" << sdf_rays << ";sdf_cone=" << num(sdf_cone_degrees)
      << ";sdf_weights=inverse_angle_sampled;sdf_outliers=mad1.5";
  if (enabled("sc"))
    s << ";sc_bins=" << sc_distance_bins << "x" << sc_angle_bins << ";sc_clusters=" << sc_clusters
      << ";sc_sample_rows=" << sc_sample_rows << ";seed=" << seed;
  if (enabled("base")) s << ";base_height_fraction=" << num(base_height_fraction);
  s << ";" << preparation.key();
  return s.str();
}

FaceFeatures compute_shape_features(const Mesh& stored, const FeatureOptions& options,
                                    PreparationReport* report) {
  options.validate();
  if (const std::string p = mesh_problem(stored); !p.empty())
    throw PreconditionError("features: mesh: " + p);
  // Every feature is computed on the prepared working copy and then spread back onto the
  // stored faces (docs/PREPARATION.md); the stored mesh is not changed.
  const PreparedShape prepared = prepare_shape(stored, options.preparation);
  if (report) *report = prepared.report;
  const Mesh& mesh = prepared.mesh;
  const std::vector<std::string> names = options.enabled_names();
  const int nf = mesh.num_faces();
  FaceFeatures out;
  out.names = names;
  out.categories.assign(names.size(), 0);
  out.values = Eigen::MatrixXd::Zero(nf, static_cast<Eigen::Index>(names.size()));
  auto col = [&](const std::string& n) { return out.column(n); };
  const bool need_graph =
      options.enabled("agd") || options.enabled("sc") || options.enabled("base");
  const bool need_samples = options.enabled("agd") || options.enabled("sc");

  VertexGraph graph;
  GeodesicSamples samples;
  Eigen::VectorXd gc, cf, sdf, base;
  tbb::parallel_invoke(
      [&] {
        if (!need_graph) return;
        graph = mesh_edge_graph(mesh.V, mesh.F, prepared.bridges);
        tbb::parallel_invoke(
            [&] {
              if (need_samples) samples = sample_geodesics(mesh, graph, options.geodesic_samples);
            },
            [&] {
              if (options.enabled("base"))
                base = base_distance_feature(mesh, graph, options.up, options.base_height_fraction);
            });
      },
      [&] {
        if (options.enabled("sdf")) {
          SdfOptions so;
          so.rays = options.sdf_rays;
          so.cone_degrees = options.sdf_cone_degrees;
          sdf = sdf_feature(mesh, so);
        }
      },
      [&] {
        if (options.enabled("gc")) gc = gaussian_curvature_feature(mesh);
        if (options.enabled("cf")) cf = conformal_factor_feature(mesh);
      });
  if (col("agd") >= 0) out.values.col(col("agd")) = agd_feature(mesh, samples);
  if (col("gc") >= 0) out.values.col(col("gc")) = gc;
  if (col("cf") >= 0) out.values.col(col("cf")) = cf;
  if (col("sdf") >= 0) out.values.col(col("sdf")) = sdf;
  if (col("sc") >= 0) {
    out.categories[col("sc")] = std::max(1, options.sc_clusters);
    out.values.col(col("sc")).setConstant(-1);
    out.sc_histograms =
        shape_context_histograms(mesh, samples, options.sc_distance_bins, options.sc_angle_bins);
  }
  if (col("normal") >= 0)
    out.values.col(col("normal")) = normal_orientation_feature(mesh, options.up);
  if (col("base") >= 0) out.values.col(col("base")) = base;
  // Belt and braces: the contract is "finite everywhere".
  for (Eigen::Index i = 0; i < out.values.size(); ++i)
    if (!std::isfinite(out.values.data()[i])) out.values.data()[i] = 0;
  out.values = to_stored_faces(prepared, out.values);
  if (out.sc_histograms.rows() > 0)
    out.sc_histograms = to_stored_faces(prepared, out.sc_histograms);
  return out;
}

ShapeContextSample::ShapeContextSample(long total, long sample_rows, std::uint64_t seed)
    : total_(std::max(0L, total)),
      n_(std::clamp(sample_rows, 0L, std::max(0L, total))),
      seed_(seed) {}

void ShapeContextSample::add(const Eigen::MatrixXf& H) {
  const long rows = static_cast<long>(H.rows());
  const long shape = shape_++;
  if (rows == 0 || n_ == 0) return;
  if (X_.cols() != H.cols()) X_.resize(n_, H.cols());
  // (a·n fits: a <= total rows of a collection, n <= the sample size.)
  const long from = (seen_ * n_) / total_, to = std::min(n_, ((seen_ + rows) * n_) / total_);
  seen_ += rows;
  const long take = std::min(to - from, rows);
  // A partial Fisher–Yates shuffle of the shape's row indices with a fixed generator (mt19937_64
  // is specified exactly; the modulo's bias is below 2^-40 for any mesh size).
  std::mt19937_64 rng(seed_ ^ (0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(shape + 1)));
  std::vector<long> order(static_cast<size_t>(rows));
  for (long r = 0; r < rows; ++r) order[static_cast<size_t>(r)] = r;
  for (long t = 0; t < take && next_ < n_; ++t) {
    const long pick = t + static_cast<long>(rng() % static_cast<std::uint64_t>(rows - t));
    std::swap(order[static_cast<size_t>(t)], order[static_cast<size_t>(pick)]);
    X_.row(next_++) = H.row(order[static_cast<size_t>(t)]).cast<double>();
  }
}

Eigen::MatrixXd fit_shape_context_centers(const std::vector<FaceFeatures>& features,
                                          const FeatureOptions& options) {
  long total = 0;
  int bins = 0;
  for (const FaceFeatures& f : features)
    if (f.sc_histograms.rows() > 0)
      total += f.sc_histograms.rows(), bins = static_cast<int>(f.sc_histograms.cols());
  if (total == 0 || bins == 0) return Eigen::MatrixXd(0, bins);
  ShapeContextSample sample(total, options.sc_sample_rows, options.seed);
  for (const FaceFeatures& f : features) sample.add(f.sc_histograms);
  return fit_shape_context_centers(sample, options);
}

Eigen::MatrixXd fit_shape_context_centers(const ShapeContextSample& sample,
                                          const FeatureOptions& options) {
  const Eigen::MatrixXd X = sample.rows();
  if (X.rows() == 0) return Eigen::MatrixXd(0, X.cols());
  KMeansOptions ko;
  ko.seed = options.seed;
  return kmeans(X, std::max(1, options.sc_clusters), ko).centers;
}

void apply_shape_context_centers(FaceFeatures& f, const Eigen::MatrixXd& centers,
                                 bool keep_histograms) {
  const int c = f.column("sc");
  if (c < 0) return;
  if (f.sc_histograms.rows() == f.num_faces() && centers.rows() > 0 &&
      centers.cols() == f.sc_histograms.cols())
    f.values.col(c) = assign_shape_context(f.sc_histograms, centers).cast<double>();
  else
    f.values.col(c).setZero();
  if (!keep_histograms) f.sc_histograms.resize(0, 0);
}

void apply_shape_context_centers(std::vector<FaceFeatures>& features,
                                 const Eigen::MatrixXd& centers, bool keep_histograms) {
  for (FaceFeatures& f : features) apply_shape_context_centers(f, centers, keep_histograms);
}

Eigen::MatrixXd quantize_shape_context(std::vector<FaceFeatures>& features,
                                       const FeatureOptions& options, bool keep_histograms) {
  if (!options.enabled("sc")) return {};
  const Eigen::MatrixXd centers = fit_shape_context_centers(features, options);
  apply_shape_context_centers(features, centers, keep_histograms);
  return centers;
}

std::vector<FaceFeatures> compute_collection_features(const std::vector<Shape>& shapes,
                                                      const FeatureOptions& options,
                                                      Progress* progress) {
  options.validate();
  for (const Shape& s : shapes)
    if (const std::string p = mesh_problem(s.mesh); !p.empty()) throw InputError(s.name, "mesh", p);
  std::vector<FaceFeatures> out(shapes.size());
  tbb::parallel_for(size_t(0), shapes.size(), [&](size_t i) {
    out[i] = compute_shape_features(shapes[i].mesh, options);
    if (progress) progress->tick();
  });
  quantize_shape_context(out, options);
  return out;
}

}  // namespace partsynth

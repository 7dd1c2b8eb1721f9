#pragma once
/// Feature computation, the first step of co-analysis (thesis §4.2.1, §5.2): per-face AGD,
/// Gaussian curvature, conformal factor, SDF, Shape Context, normal orientation and geodesic
/// distance from the base (§3.1.1), for every shape of a collection, with the Shape Context
/// quantized by k-means over the collection (Hu et al. 2012) and results cached in the database
/// (the thesis's feature export/import).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "partsynth/coanalysis/features/face_features.h"
#include "partsynth/coanalysis/preparation/prepare_shape.h"
#include "partsynth/core/progress.h"
#include "partsynth/core/shape.h"

namespace partsynth {

class Database;

/// Every feature, in column order.
inline const std::vector<std::string>& feature_names() {
  static const std::vector<std::string> names{"agd", "gc", "cf", "sdf", "sc", "normal", "base"};
  return names;
}

struct FeatureOptions {
  /// Up axis of the shapes (unit or not; normalized internally): "normal" and "base" use it.
  Eigen::Vector3d up{0, 1, 0};
  /// Per feature, in the column order "agd","gc","cf","sdf","sc","normal","base"; 0 disables
  /// (column omitted). Missing = 1. Only zero / non-zero matters here; clustering uses values.
  std::map<std::string, double> weights;

  /// Geodesic sample points (farthest-point sampled vertices, Dijkstra from each): the sources
  /// of the AGD estimate and the "other points" of the Shape Context.
  int geodesic_samples = 64;
  /// SDF: rays per face and full cone opening angle (CGAL's defaults: 25 rays, 120°).
  int sdf_rays = 25;
  double sdf_cone_degrees = 120;
  /// Shape Context histogram: geodesic-distance bins × angle-to-normal bins.
  int sc_distance_bins = 5;
  int sc_angle_bins = 6;
  /// Shape Context clusters (k of the collection-wide k-means, §5.2) and the most histogram
  /// rows the k-means is fitted on (rows are sampled evenly; all faces are then assigned).
  int sc_clusters = 10;
  int sc_sample_rows = 20000;
  /// Seed of the k-means (deterministic for a given seed).
  std::uint64_t seed = 1;
  /// Base distance sources: vertices within this fraction of the height range above the lowest.
  double base_height_fraction = 0.01;
  /// How the stored mesh is prepared before any feature is computed (welding, faces set aside,
  /// winding, components; docs/PREPARATION.md). Part of settings_key().
  PreparationOptions preparation;

  /// Weight of `name` (1 when missing).
  double weight(const std::string& name) const;
  /// True when `name` has a non-zero weight.
  bool enabled(const std::string& name) const { return weight(name) != 0; }
  /// Enabled feature names in column order.
  std::vector<std::string> enabled_names() const;
  /// Canonical text of every option that changes the stored values (the enabled columns, up,
  /// samples, rays, cone, bins, clusters, seed, …) — the cache's settings key.
  std::string settings_key() const;
  /// Throws UsageError naming the option when a value a user sets (weights, up, samples, rays,
  /// sc_clusters) is out of range, PreconditionError for the other settings.
  void validate() const;
};

/// Features of one mesh without the collection-level Shape Context quantization: the "sc"
/// column holds −1 and the raw histograms are in FaceFeatures::sc_histograms (#F by
/// sc_distance_bins·sc_angle_bins, rows sum to 1). Every value is finite for any valid mesh
/// (boundaries, non-manifold edges, several components, zero-area faces, one face).
/// The features are computed on the working copy of prepare_shape(mesh, options.preparation)
/// (welded, degenerate and duplicate faces set aside, winding made consistent, components
/// bridged) and returned per face of `mesh`: a face set aside gets the values of the face it
/// duplicates or of a neighbour. `report` (optional) receives what the preparation did.
/// @throws PreconditionError on an invalid mesh (wrong shapes, index out of range, non-finite
///         V); for options as FeatureOptions::validate.
FaceFeatures compute_shape_features(const Mesh& mesh, const FeatureOptions& options,
                                    PreparationReport* report = nullptr);

/// Replace the "sc" column of every shape by its Shape Context cluster index 0..k-1, k-means
/// over the histograms of all shapes (§5.2 after Hu et al. 2012), and clear sc_histograms
/// unless keep_histograms. No-op when sc is disabled. Returns the k × bins cluster centers.
Eigen::MatrixXd quantize_shape_context(std::vector<FaceFeatures>& features,
                                       const FeatureOptions& options, bool keep_histograms = false);

/// The rows of the Shape Context k-means sample, taken shape by shape as the histograms go by
/// (the database path never holds every shape's histograms). Of `total` rows in the collection,
/// n = min(total, sample_rows) are taken: shape s, whose rows are the global rows [a, b), gives
/// floor(b·n/total) − floor(a·n/total) of its rows, drawn at random without replacement (seeded
/// by `seed` and s). Evenly strided rows would alias with the meshes' structure: the shapes of
/// one family often have similar face orders, and at a stride of ~1,400 rows (20,000 rows of
/// 10,000 chairs) every chair gave the same two places.
class ShapeContextSample {
 public:
  ShapeContextSample(long total, long sample_rows, std::uint64_t seed);
  /// The next shape's histograms (its rows in order; 0 rows: a shape without faces).
  void add(const Eigen::MatrixXf& histograms);
  /// The rows taken so far (n × bins once every shape was added).
  Eigen::MatrixXd rows() const { return X_.topRows(next_); }

 private:
  long total_, n_, next_ = 0, seen_ = 0;
  std::uint64_t seed_;
  long shape_ = 0;
  Eigen::MatrixXd X_;
};

/// k-means centers (k by bins) of the Shape Context histograms of all shapes, fitted on at most
/// options.sc_sample_rows rows (ShapeContextSample); 0 rows when none.
Eigen::MatrixXd fit_shape_context_centers(const std::vector<FaceFeatures>& features,
                                          const FeatureOptions& options);
/// The same from the rows a ShapeContextSample took (0 rows when it took none).
Eigen::MatrixXd fit_shape_context_centers(const ShapeContextSample& sample,
                                          const FeatureOptions& options);
/// Set every shape's "sc" column to the nearest of `centers` for its histograms (0 when it has
/// none), and clear sc_histograms unless keep_histograms.
void apply_shape_context_centers(std::vector<FaceFeatures>& features,
                                 const Eigen::MatrixXd& centers, bool keep_histograms = false);
/// The same for one shape.
void apply_shape_context_centers(FaceFeatures& features, const Eigen::MatrixXd& centers,
                                 bool keep_histograms = false);

/// All shapes, in parallel over shapes (TBB), with the SC quantized by k-means over the whole
/// collection (§5.2). One tick of `progress` per shape.
/// @throws InputError "SHAPE: mesh: PROBLEM" for an invalid mesh, UsageError for bad options.
std::vector<FaceFeatures> compute_collection_features(const std::vector<Shape>& shapes,
                                                      const FeatureOptions& options,
                                                      Progress* progress = nullptr);

/// What load_or_compute_features did.
struct FeatureCacheReport {
  int computed = 0;                    ///< shapes whose features were computed (and stored)
  int cached = 0;                      ///< shapes read from the database
  bool quantization_computed = false;  ///< the SC k-means ran (false: centers read from the DB)
  /// Per shape (id order): what the preparation did (computed with the features and cached
  /// with them, stage "preparation").
  std::vector<std::string> shape_names;
  std::vector<PreparationReport> preparation;
};

/// compute_collection_features over the database's shapes (id order), read from / written to
/// its result cache: stage "features", per shape keyed by the shape's geometry hash
/// (Database::geometry_hash: labels do not matter, so relabeling keeps the cache) and
/// settings_key() (raw features incl. SC histograms), plus one collection-wide result (shape "")
/// holding the SC cluster centers, keyed by the hash of all shapes' names and geometry hashes. Only
/// missing shapes are computed; a shape stored with every feature on serves any subset of the
/// columns (the viewer's color map asks for all seven, a default coanalyze five), and a subset
/// leaving out only inexpensive features (gc, cf, normal, base) is computed and stored with every
/// feature on. `report` (optional) tells how many were computed vs cached (read).
/// Memory and interruption: the shapes go by in batches of 64 — loaded, computed in parallel,
/// stored in one transaction per batch (a killed or failed run keeps every finished batch, the
/// rerun computes only the rest) — and the SC histograms are not kept: the k-means sample rows
/// are taken as they go by (the same rows as fit_shape_context_centers over all shapes), and when
/// the centers are new each shape's histograms are read back from the cache once to assign them.
/// What stays in memory per shape is the returned feature values.
std::vector<FaceFeatures> load_or_compute_features(Database& db, const FeatureOptions& options,
                                                   Progress* progress = nullptr,
                                                   FeatureCacheReport* report = nullptr);

}  // namespace partsynth

#pragma once
/// The co-analysis stage (thesis §4.2, Figure 4.2): per-face features (§4.2.1) → individual
/// segmentation per shape (§4.2.2) → segment clustering (§4.2.3) → optional refinement (after
/// Sidi et al. 2011 / Meng et al. 2013) → per-face labels consistent across the collection,
/// which the parameterization stage (`analyze`, §4.3) then reads from the database.
#include <map>
#include <string>
#include <vector>

#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/refinement/refine_labels.h"
#include "partsynth/core/progress.h"
#include "partsynth/core/shape.h"

namespace partsynth {

class Database;

struct CoanalysisOptions {
  /// Feature computation; `features.weights` (per feature name, missing = 1, 0 = off) are also
  /// the clustering weights of eq. 4.2.
  FeatureOptions features;
  std::string segmentation = "ncuts";  ///< make_segmentation_algorithm name
  int segments = 8;                    ///< segments per shape (ignored by data-driven methods)
  std::string clustering = "histogram";  ///< make_clustering_algorithm name
  int clusters = 3;                    ///< k (ignored with auto_clusters or passthrough)
  bool auto_clusters = false;          ///< estimate k from the eigengap
  bool refine = false;                 ///< run the label refinement after clustering
  RefinementOptions refinement;
  /// Per feature name the exponent of the refinement's label model (missing = 1), used when
  /// refinement.model.feature_weights is empty. Default: uniform weight 1 on the features that
  /// describe a part's local shape and placement — SDF, normal orientation, distance from the
  /// base (Sidi et al. 2011's statistical model) and the quantized Shape Context — and 0 on
  /// the intrinsic AGD / curvature / conformal factor (Meng et al. 2013 likewise weight them
  /// lower in refinement). Tuned on the COSEG chairs (BENCHMARKS.md): with the local-scaling
  /// clustering, adding the Shape Context lifts accuracy with refinement 0.886 → 0.890 (its
  /// weight 0.5 or 1 alike); AGD at 0.5 lowers it to 0.865.
  std::map<std::string, double> refinement_weights{{"agd", 0}, {"gc", 0}, {"cf", 0}};
  /// Name each new label after the stored label it overlaps most (by area, one-to-one), when the
  /// database's shapes are labeled; otherwise (default) "label0".."label{k-1}". Naming only:
  /// the stored labels never influence the co-analysis itself.
  bool keep_names = false;
};

/// Everything the stage computed, per shape in collection order.
struct CoanalysisResult {
  std::vector<FaceFeatures> features;
  std::vector<std::vector<int>> segments;  ///< segment id per face
  std::vector<std::vector<int>> clusters;  ///< label per face after clustering
  std::vector<std::vector<int>> labels;    ///< final label per face (= clusters without refine)
  int num_labels = 0;                      ///< labels 0..num_labels-1 (dense)
};

/// Per-column clustering weights of `layout` from the feature options (missing name = 1).
std::vector<double> clustering_weights(const FaceFeatures& layout, const FeatureOptions& options);

/// The refinement options with per-column model weights filled from `refinement_weights` (when
/// options.refinement.model.feature_weights is empty).
RefinementOptions refinement_options(const FaceFeatures& layout, const CoanalysisOptions& options);

/// Segment every shape in parallel (TBB) with options.segmentation / options.segments; one
/// progress tick per shape. @throws UsageError for an unknown method, InputError naming the shape
/// when its segmentation fails.
std::vector<std::vector<int>> segment_shapes(const std::vector<Shape>& shapes,
                                             const CoanalysisOptions& options,
                                             Progress* progress = nullptr);

/// Clustering → refinement (when options.refine) on precomputed features and segments
/// (features may be empty when the clustering needs none and refine is off). Labels are
/// renumbered densely 0..k-1 in order of first appearance.
/// @throws UsageError for bad options or inputs (see the clustering and refinement functions).
CoanalysisResult cluster_and_refine(const std::vector<Shape>& shapes,
                                    std::vector<FaceFeatures> features,
                                    std::vector<std::vector<int>> segments,
                                    const CoanalysisOptions& options, Progress* progress = nullptr);

/// segment_shapes, then cluster_and_refine (features precomputed, see above).
CoanalysisResult coanalyze_shapes(const std::vector<Shape>& shapes,
                                  std::vector<FaceFeatures> features,
                                  const CoanalysisOptions& options, Progress* progress = nullptr);

/// What coanalyze_database did.
struct CoanalyzeReport {
  int shapes = 0;
  int num_labels = 0;
  std::vector<std::string> label_names;
  FeatureCacheReport features;
  double seconds_features = 0, seconds_segmentation = 0, seconds_clustering = 0,
         seconds_refinement = 0;
};

/// The whole stage over a collection database: features from the result cache or computed
/// (load_or_compute_features), segmentations from the result cache or computed and stored
/// (segment_database / load_segmentations, segmentation_store.h), clustering, refinement, then the label set and every
/// shape's per-face labels written in ONE transaction (a failure leaves the database as it was).
/// Writing the labels changes the shapes' content hashes, so a stored parameterization becomes
/// stale and `analyze` must run again. A progress bar per step is drawn when `show_progress`.
/// @throws UsageError / InputError as the steps, StoreError for database failures.
CoanalyzeReport coanalyze_database(Database& db, const CoanalysisOptions& options,
                                   bool show_progress = true);

}  // namespace partsynth

#pragma once
/// The co-analysis stage (thesis §4.2, Figure 4.2): per-face features (§4.2.1) → individual
/// segmentation per shape (§4.2.2) → segment clustering (§4.2.3) → optional refinement (after
/// Sidi et al. 2011 / Meng et al. 2013) → per-face labels consistent across the collection,
/// which the parameterization stage (`analyze`, §4.3) then reads from the database.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "partsynth/coanalysis/evaluation/label_diagnostics.h"
#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/refinement/refine_labels.h"
#include "partsynth/core/progress.h"
#include "partsynth/core/shape.h"

namespace partsynth {

class Database;

/// The co-analysis's default feature weights: all 1 except "gc" and "cf" at 0. On the COSEG
/// chairs Gaussian curvature and the conformal factor separate parts by mesh detail rather than
/// function: with them at 1 accuracy with refinement drops 0.96 → 0.64 (at 0.25: 0.958).
inline const std::map<std::string, double>& coanalysis_feature_weights() {
  static const std::map<std::string, double> w{{"gc", 0}, {"cf", 0}};
  return w;
}

/// FeatureOptions with coanalysis_feature_weights().
inline FeatureOptions coanalysis_feature_options() {
  FeatureOptions o;
  o.weights = coanalysis_feature_weights();
  return o;
}

struct CoanalysisOptions {
  /// Feature computation; `features.weights` (per feature name, missing = 1, 0 = off) are also
  /// the clustering weights of eq. 4.2. Default: every feature at 1 except Gaussian curvature
  /// and conformal factor at 0 (coanalysis_feature_weights()).
  FeatureOptions features = coanalysis_feature_options();
  /// make_segmentation_algorithm name. Default "auto": on the prepared working copy, pieces of
  /// many-component shapes as segments, ncuts inside large pieces (auto_segmentation.h); on a
  /// clean single-shell mesh it is exactly "ncuts".
  std::string segmentation = "auto";
  int segments = 8;                      ///< segments per shape (a budget for "auto"; ignored by
                                         ///< data-driven methods)
  std::string clustering = "histogram";  ///< make_clustering_algorithm name
  int clusters = 3;                      ///< k (ignored with auto_clusters or passthrough)
  bool auto_clusters = false;            ///< estimate k from the eigengap
  /// Run the label refinement after clustering (default on: on the 23 COSEG chairs 88.4 % → 95.9 %;
  /// `--no-refine` on the command line). Never with the passthrough clustering: an imported
  /// segmentation passed through is kept exactly (thesis §4.2.3).
  bool refine = true;
  bool refines() const { return refine && clustering != "passthrough"; }
  RefinementOptions refinement;
  /// Per feature name the exponent of the refinement's label model (missing = 1), used when
  /// refinement.model.feature_weights is empty. Default: Sidi et al. 2011's statistical model —
  /// SDF 1, normal orientation 2, distance from the base 1 — and 0 on the intrinsic AGD /
  /// curvature / conformal factor (Meng et al. 2013 likewise weight them lower in refinement)
  /// and on the quantized Shape Context (it already drove the clustering). Tuned on the COSEG
  /// chairs (docs/BENCHMARKS.md "Co-analysis"): a normal weight above 1 is what lets a stool's
  /// seat (horizontal, but at the top like a back) be labeled seat; with the smoothed label
  /// model (LabelModelOptions::kernel_bins) accuracy with refinement is 0.959 at 2, 0.94–0.966
  /// over 1.75–2.5; 1.25 falls back to 0.88; Shape Context at 0.5 0.88 (measured with an earlier
  /// SDF).
  std::map<std::string, double> refinement_weights{
      {"agd", 0}, {"gc", 0}, {"cf", 0}, {"sc", 0}, {"normal", 2.0}};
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
/// @throws UsageError for bad user options, PreconditionError for inconsistent inputs (see the
///         clustering and refinement functions).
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
  LabelDiagnostics diagnostics;  ///< per label shapes and area; warnings when degenerate
  double seconds_features = 0, seconds_segmentation = 0, seconds_clustering = 0,
         seconds_refinement = 0;
};

/// Watches coanalyze_database's steps — "features", "segment", "refine" (each with a counter
/// ticked once per shape, or per shape and round for "refine"), "cluster" and "write" (counters
/// with total 0) — e.g. to forward progress to a job status and to cancel. `begin` runs before a
/// step and may throw to stop the stage (nothing is written then; "write" is the last chance);
/// `end` runs after the step's work, also when the work threw — always while the step's counter
/// still exists, so a watcher of the counter can stop there. Either may be empty.
struct CoanalysisSteps {
  std::function<void(const std::string& step, const Progress& counter)> begin;
  std::function<void(const std::string& step)> end;
};

/// The whole stage over a collection database: features from the result cache or computed
/// (load_or_compute_features), segmentations from the result cache or computed and stored
/// (segment_database / load_segmentations, segmentation_store.h), clustering, refinement, then the
/// label set and every shape's per-face labels written in ONE transaction (a failure leaves the
/// database as it was). Writing the labels changes the shapes' content hashes, so a stored
/// parameterization becomes stale and `analyze` must run again. A progress bar per step is drawn
/// when `show_progress`; `steps` (optional) is told about each step.
/// @throws UsageError / InputError as the steps, StoreError for database failures, and
///         whatever `steps` throws.
CoanalyzeReport coanalyze_database(Database& db, const CoanalysisOptions& options,
                                   bool show_progress = true, const CoanalysisSteps& steps = {});

}  // namespace partsynth

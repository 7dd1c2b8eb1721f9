#pragma once
/// One shape's entry in the database's feature cache (stage "features" of the result table,
/// the thesis's feature export/import, §4.2.1): under which settings a shape's features are
/// stored, reading an entry that serves given options, and storing one computed elsewhere — on
/// a Dask worker (docs/SCALE.md) — so that load_or_compute_features reads it instead of
/// computing. Entries are keyed by the shape's geometry hash (Database::geometry_hash), so
/// relabeling keeps them.
#include <optional>
#include <string>

#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/preparation/preparation_report.h"
#include "partsynth/store/database.h"

namespace partsynth {

/// Stage names in the result table: the per-shape features (and the collection's Shape Context
/// centers, shape ""), and each shape's preparation report.
inline constexpr const char* k_features_stage = "features";
inline constexpr const char* k_preparation_stage = "preparation";

/// The settings hash features computed with `options` are stored under (its settings_key()).
std::string feature_settings_hash(const FeatureOptions& options);

/// The settings hash a shape's preparation report is stored under (options.preparation.key()).
std::string preparation_settings_hash(const FeatureOptions& options);

/// The options the features serving `options` are computed with: `options` itself, or the same
/// with every feature on when it leaves out only inexpensive features (gc, cf, normal, base —
/// the co-analysis default drops Gaussian curvature and conformal factor: ~15 of ~160 ms on a
/// 10k-face shape), so that the stored entry also serves a later color map or other weights.
FeatureOptions feature_options_to_compute(const FeatureOptions& options);

/// The stored features of shape `name` (geometry hash `geometry`, `num_faces` faces) with
/// exactly the columns options.enabled_names(): an entry stored for `options`, or the columns
/// of an entry stored with every feature on; raw Shape Context histograms, "sc" still −1.
/// nullopt when there is none or it does not fit.
std::optional<FaceFeatures> read_cached_features(const Database& db, const std::string& name,
                                                 const std::string& geometry, int num_faces,
                                                 const FeatureOptions& options);

/// `f` restricted to `names` (a subset of its columns, in its order), with the Shape Context
/// histograms when "sc" is among them.
FaceFeatures select_feature_columns(const FaceFeatures& f, const std::vector<std::string>& names);

/// Store features of shape `name` computed with feature_options_to_compute(options) (checked:
/// the columns and the face count must fit, every value finite) and its preparation report.
/// @throws InputError naming the shape when `computed` does not fit.
void store_computed_features(Database& db, const std::string& name, const std::string& geometry,
                             int num_faces, const FeatureOptions& options,
                             const FaceFeatures& computed, const PreparationReport& preparation);

}  // namespace partsynth

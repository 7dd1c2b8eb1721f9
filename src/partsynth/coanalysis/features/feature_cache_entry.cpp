#include "partsynth/coanalysis/features/feature_cache_entry.h"

#include "partsynth/coanalysis/features/feature_cache.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"

namespace partsynth {

std::string feature_settings_hash(const FeatureOptions& options) {
  return to_hex(Hasher().str(options.settings_key()).value());
}

std::string preparation_settings_hash(const FeatureOptions& options) {
  return to_hex(Hasher().str(options.preparation.key()).value());
}

namespace {

/// The same options with every feature on.
FeatureOptions every_feature(const FeatureOptions& options) {
  FeatureOptions every = options;
  every.weights.clear();
  return every;
}

}  // namespace

FeatureOptions feature_options_to_compute(const FeatureOptions& options) {
  const FeatureOptions every = every_feature(options);
  if (feature_settings_hash(every) == feature_settings_hash(options)) return options;
  for (const std::string& n : every.enabled_names())
    if (!options.enabled(n) && n != "gc" && n != "cf" && n != "normal" && n != "base")
      return options;
  return every;
}

FaceFeatures select_feature_columns(const FaceFeatures& f, const std::vector<std::string>& names) {
  FaceFeatures out;
  out.names = names;
  out.values.resize(f.values.rows(), static_cast<Eigen::Index>(names.size()));
  for (size_t j = 0; j < names.size(); ++j) {
    const int c = f.column(names[j]);
    out.values.col(static_cast<Eigen::Index>(j)) = f.values.col(c);
    out.categories.push_back(f.categories[static_cast<size_t>(c)]);
  }
  if (out.column("sc") >= 0) out.sc_histograms = f.sc_histograms;
  return out;
}

std::optional<FaceFeatures> read_cached_features(const Database& db, const std::string& name,
                                                 const std::string& geometry, int num_faces,
                                                 const FeatureOptions& options) {
  const std::string settings = feature_settings_hash(options);
  if (const auto blob = db.get_result(k_features_stage, name, settings, geometry))
    if (auto f = decode_face_features(*blob);
        f && f->names == options.enabled_names() && f->num_faces() == num_faces)
      return f;
  // An entry with every feature on serves any subset of its columns: each column's values do
  // not depend on which others are computed (FeatureCache.SubsetsAreReadFromAFullEntry).
  const FeatureOptions every = every_feature(options);
  const std::string every_settings = feature_settings_hash(every);
  if (every_settings == settings) return std::nullopt;
  if (const auto blob = db.get_result(k_features_stage, name, every_settings, geometry))
    if (const auto g = decode_face_features(*blob);
        g && g->names == every.enabled_names() && g->num_faces() == num_faces)
      return select_feature_columns(*g, options.enabled_names());
  return std::nullopt;
}

void store_computed_features(Database& db, const std::string& name, const std::string& geometry,
                             int num_faces, const FeatureOptions& options,
                             const FaceFeatures& computed, const PreparationReport& preparation) {
  const FeatureOptions used = feature_options_to_compute(options);
  if (computed.names != used.enabled_names() || computed.num_faces() != num_faces ||
      computed.categories.size() != computed.names.size())
    throw InputError(name, "features",
                     "the computed features do not fit the shape and options (" +
                         std::to_string(computed.num_faces()) + " rows, " +
                         std::to_string(computed.names.size()) + " columns)");
  if (!computed.values.array().isFinite().all())
    throw InputError(name, "features", "a computed feature value is not finite");
  const int sc = computed.column("sc");
  if (sc >= 0 && computed.sc_histograms.rows() != num_faces)
    throw InputError(name, "features", "the Shape Context histograms are missing");
  db.put_result(k_features_stage, name, feature_settings_hash(used), geometry,
                encode_face_features(computed));
  db.put_result(k_preparation_stage, name, preparation_settings_hash(options), geometry,
                encode_preparation_report(preparation));
}

}  // namespace partsynth

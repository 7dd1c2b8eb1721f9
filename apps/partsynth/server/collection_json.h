#pragma once
/// The /api/collection answer (docs/API.md "Collection"): labels with colors, shapes with their
/// face counts and labels, and the relations with their parameter ranges and score densities
/// (the sliders' density strips, thesis §5.4 / §6.3).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "partsynth/explore/collection_context.h"
#include "partsynth/param/relation.h"
#include "partsynth/store/database.h"

namespace partsynth::server {

/// Bins of a relation parameter's density histogram.
inline constexpr int k_density_bins = 32;

/// "#rrggbb" of a color in [0, 1].
std::string color_hex(const Color& c);

/// Histogram of the scores of parameter `param` of `relation` over [score_min, score_max] in
/// `bins` bins, scaled so the fullest bin is 1 (all zeros without edges). With an empty range
/// every score falls in the first bin.
std::vector<double> score_density(const Relation& relation, int param, int bins = k_density_bins);

/// The answer: {"name", "family", "shape_count", "analyzed", "analysis_stale", "labels",
/// "shapes", "relations"}; relations come from `ctx` (none when null). Reads the shapes' labels,
/// never their meshes (Database::list_shape_labels).
nlohmann::json build_collection_json(const Database& db, const CollectionContext* ctx,
                                     bool analysis_stale);

/// GET /api/collection?shapes=none: the collection answer without its "shapes" (they are paged
/// through GET /api/shapes); "shape_count" stays.
nlohmann::json collection_without_shapes(const nlohmann::json& collection);

/// GET /api/shapes?offset=&limit=: {"total", "offset", "limit", "shapes"} with the entries
/// [offset, offset + limit) of the collection answer's "shapes" (fewer at the end, none past it).
nlohmann::json shape_page_json(const nlohmann::json& collection, long offset, long limit);

}  // namespace partsynth::server

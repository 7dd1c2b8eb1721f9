#pragma once
/// One shape's part of `analyze` (thesis §4.3.1–4.3.2): its shape graph and the spatial features
/// of its adjacency edges, their stored form (stage "graph" of the result table, keyed by the
/// per-shape settings and the shape's content hash), and storing one computed elsewhere — on a
/// Dask worker (docs/SCALE.md) — so that analyze_database reads it instead of computing.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "partsynth/core/shape.h"
#include "partsynth/param/collection_analysis.h"
#include "partsynth/store/database.h"

namespace partsynth {

/// A shape's graph and the feature vector x of each of its adjacency edges (edge order).
struct ShapeAnalysis {
  ShapeGraph graph;
  std::vector<Eigen::Vector4d> features;
};

/// build_shape_graph with options.graph_options(), then edge_features.
ShapeAnalysis analyze_shape(const Shape& shape, const AnalysisOptions& options);

/// The settings hash per-shape results are stored under (options.shape_cache_key()).
std::string shape_analysis_settings_hash(const AnalysisOptions& options);

/// JSON pointer of the first NaN or infinite number in `j` ("" when every number is finite).
/// JSON has no such numbers: nlohmann would write them as null, which no later read accepts.
std::string first_non_finite(const nlohmann::json& j, const std::string& at = "");

/// The stored form (JSON text) of shape `name`'s analysis.
/// @throws InputError naming the shape and the value's JSON pointer when a value is NaN or
///         infinite (its geometry is degenerate): such a result is never stored.
std::string encode_shape_analysis(const std::string& name, const ShapeAnalysis& analysis);

/// Inverse of encode_shape_analysis. @throws StoreError when `blob` is not one.
ShapeAnalysis decode_shape_analysis(const std::string& blob);

/// True when `row` has a stored analysis for `options` that is still valid (readable, computed
/// with these settings from the shape as it is now).
bool has_shape_analysis(const Database& db, const Database::ShapeRow& row,
                        const AnalysisOptions& options);

/// Store `blob` (encode_shape_analysis of the shape as stored now) as `row`'s analysis.
/// @throws InputError naming the shape when the blob cannot be read back.
void store_shape_analysis(Database& db, const Database::ShapeRow& row,
                          const AnalysisOptions& options, const std::string& blob);

}  // namespace partsynth

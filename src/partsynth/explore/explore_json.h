#pragma once
/// JSON forms of the exploration results: the data contract a viewer draws from (session shape,
/// moved OBBs, best fits, part edits). OBBs use graph_json's obb_to_json form.
#include <nlohmann/json.hpp>
#include <vector>

#include "partsynth/explore/best_fit.h"
#include "partsynth/explore/edit_parameters.h"
#include "partsynth/explore/session.h"
#include "partsynth/explore/session_parts.h"
#include "partsynth/explore/similarity.h"

namespace partsynth {

/// {"scale", "rotation": [9, column-major], "translation": [3], "matrix": [16, column-major]}.
nlohmann::json similarity_to_json(const Similarity& T);

/// {"edge", "requested", "parameters", "delta", "clamped", "edges", "notices",
///  "moves": [{"part", "edge", "anchor", "obb", "transform", "features", "rotation_skipped"}]}.
nlohmann::json parameter_edit_to_json(const ParameterEdit& edit);

/// {"removed_parts", "added_parts", "added_edges", "removed_edges", "notices"}.
nlohmann::json part_edit_to_json(const PartEdit& edit);

/// [{"rank", "shape", "name", "distance"}].
nlohmann::json shape_fits_to_json(const std::vector<ShapeFit>& fits, const CollectionContext& ctx);

/// [{"rank", "shape", "name", "edge", "parts": [p, q], "parameters", "distance"}].
nlohmann::json edge_fits_to_json(const std::vector<EdgeFit>& fits, const CollectionContext& ctx);

/// The session shape without its mesh: name, origin, parts (label, origin, faces, OBB, drawn
/// OBB), adjacency edges (parts, relation, parameters and their range, features, contact),
/// symmetry groups, and the selection when given.
nlohmann::json session_shape_to_json(const SessionShape& shape, const CollectionContext& ctx,
                                     const EdgeSelection* selection = nullptr);

}  // namespace partsynth

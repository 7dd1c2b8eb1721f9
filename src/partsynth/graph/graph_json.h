#pragma once
/// JSON form of shape graphs, for the collection database and the viewer's data contract.
#include <nlohmann/json.hpp>

#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Full graph: parts (label, component, faces, OBB), adjacency (p, q, kind, contact), symmetry,
/// shape diagonal and notes. Doubles are written with full precision (round trip is exact).
nlohmann::json graph_to_json(const ShapeGraph& graph);
/// Inverse of graph_to_json. @throws StoreError on a malformed document.
ShapeGraph graph_from_json(const nlohmann::json& j);

/// An OBB as {"center":[3], "axes":[9, column-major], "half_extents":[3], "variances":[3]}.
nlohmann::json obb_to_json(const Obb& obb);
Obb obb_from_json(const nlohmann::json& j);

}  // namespace partsynth

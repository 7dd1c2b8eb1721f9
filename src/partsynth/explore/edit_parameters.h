#pragma once
/// Altering the exploration parameters of a selected adjacency edge and updating the OBBs the
/// viewer draws (thesis §4.4.1, eq. 4.7–4.9, with symmetric propagation).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "partsynth/explore/obb_for_features.h"
#include "partsynth/explore/session_shape.h"

namespace partsynth {

/// One OBB moved by a parameter edit (the data contract the viewer draws).
struct ObbMove {
  int part = -1;                                       ///< the part whose OBB moved
  int edge = -1;                                       ///< the edge whose parameters placed it
  int anchor = -1;                                     ///< the part it was placed relative to
  Obb obb;                                             ///< the moved box
  Similarity transform;                                ///< maps the part's geometry OBB onto `obb`
  Eigen::Vector4d features = Eigen::Vector4d::Zero();  ///< features of the drawn pair
  bool rotation_skipped = false;                       ///< see FeatureMove
};

/// Result of a parameter edit.
struct ParameterEdit {
  int edge = -1;                     ///< the selected edge
  Eigen::VectorXd requested;         ///< y′ as asked
  Eigen::VectorXd parameters;        ///< y′ after clamping to the relation's score range
  Eigen::VectorXd delta;             ///< Δy = y′ − y, added to every propagated edge
  bool clamped = false;              ///< requested values were outside the score range
  std::vector<int> edges;            ///< edges that received Δy, selected edge first
  std::vector<ObbMove> moves;        ///< one per moved part
  std::vector<std::string> notices;  ///< clamping and skipped rotations, for the user
};

/// Set the parameters of the selected edge to `y` (1 or 2 values, the relation's num_params),
/// clamped to the relation's score range (reported in `notices`). Δy is added to every edge
/// between a part symmetric to p and a part symmetric to q (ShapeGraph::symmetric_group; those
/// results are clamped too), and for each such edge the moving part's OBB is placed by
/// obb_for_features at the visualised features clamp(x_geom + V (y − y_geom)) (eq. 4.7, clamped to
/// the relation's feature range). The first part of the selection moves; every moved part is
/// reported once (by the first edge that moved it, the selected edge first). Updates
/// shape.parameters, shape.features and shape.display_obbs.
/// @throws UsageError when the selection is invalid, the relation has no parameters, or y has
///         the wrong size or non-finite values.
ParameterEdit set_edge_parameters(SessionShape& shape, const CollectionContext& ctx,
                                  const EdgeSelection& selection, const Eigen::VectorXd& y);

/// Gizmo edit (thesis §4.4.1, Figure 4.7): the moving part's OBB was transformed to `moved`; its
/// features against the anchor's OBB (with the edge's contact normal) are centred and projected
/// (eq. 4.6), clamped, and applied with set_edge_parameters, which re-derives the OBB so that
/// parameters and picture agree. Inside the score range parameters → OBB → parameters is the
/// identity (to ~1e-12).
ParameterEdit parameters_from_obb(SessionShape& shape, const CollectionContext& ctx,
                                  const EdgeSelection& selection, const Obb& moved);

/// Check that `selection` names an edge of `shape`. @throws UsageError when none is selected or the
/// edge index is out of range.
void check_selection(const SessionShape& shape, const EdgeSelection& selection);

}  // namespace partsynth

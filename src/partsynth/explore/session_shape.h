#pragma once
/// The working copy of one shape that an exploration session edits (thesis §5.3: "a copy of the
/// shape graph is created when selecting a shape"): mesh, labels, graph, per-edge features and
/// parameters, the OBBs the viewer draws, and per-face provenance.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/explore/collection_context.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// Where a face of a session shape comes from.
struct FaceSource {
  int shape = -1;  ///< collection shape index (−1: unknown)
  int part = -1;   ///< part index in that shape's graph (−1: the face was in no part)
  int face = -1;   ///< face index in that shape's mesh
};

/// Where a part of a session shape comes from.
struct PartOrigin {
  int shape = -1;          ///< collection shape of its geometry
  int part = -1;           ///< part index in that shape's graph
  bool copy = false;       ///< made by copy_part (may carry another label: a proxy, Figure 4.8)
  bool exchanged = false;  ///< swapped in from another shape (§4.5)
};

/// Mesh-sized data, shared between history states until an edit changes the geometry.
struct SessionGeometry {
  Mesh mesh;
  Eigen::VectorXi labels;              ///< #F label per face
  Eigen::VectorXi part_of_face;        ///< #F part index (−1: in no part)
  std::vector<FaceSource> provenance;  ///< #F
};

/// A session shape. Per-edge vectors are indexed like graph.adjacency, per-part vectors like
/// graph.parts. Edges are stored with label(p) < label(q) (graph/shape_graph.h).
struct SessionShape {
  std::string name;
  int origin_shape = -1;  ///< collection shape the session started from (−1: none)
  std::shared_ptr<const SessionGeometry> geometry;
  ShapeGraph graph;
  std::vector<PartOrigin> part_origin;
  std::vector<int> edge_relation;                ///< index into the relations, −1: none
  std::vector<Eigen::Vector4d> base_features;    ///< x of the geometry (eq. 4.4–4.5)
  std::vector<Eigen::VectorXd> base_parameters;  ///< y = Vᵀ(x − x̄) of the geometry (eq. 4.6)
  std::vector<Eigen::VectorXd> parameters;       ///< current (possibly altered) y
  std::vector<Eigen::Vector4d> features;         ///< visualised features (clamped, §4.4.1)
  std::vector<Obb> display_obbs;                 ///< the OBB the viewer draws per part

  int num_parts() const { return static_cast<int>(graph.parts.size()); }
  int num_edges() const { return static_cast<int>(graph.adjacency.size()); }
  const Mesh& mesh() const { return geometry->mesh; }
};

/// An adjacency edge picked as an ordered pair (p, q) (thesis §4.4): `reversed` when the pick
/// was (stored q, stored p). The part that moves in the visualisation (and is replaced by an
/// exchange) is the first part of the pick.
struct EdgeSelection {
  int edge = -1;
  bool reversed = false;
};

/// The first part of the pick (moves in the visualisation; replaced by an exchange).
int moving_part(const ShapeGraph& graph, const EdgeSelection& selection);
/// The second part of the pick (stays).
int anchor_part(const ShapeGraph& graph, const EdgeSelection& selection);

/// The working copy of collection shape `shape` with its stored graph and features.
/// @throws UsageError when the index is out of range.
SessionShape session_shape_from_collection(const CollectionContext& ctx, int shape);

/// Recompute edge `e`'s relation, base features and parameters from the current OBBs and
/// contact, and reset its current parameters and visualised features to them.
void reset_edge(SessionShape& shape, const CollectionContext& ctx, int e);

/// The stored edge between parts a and b (either order), or −1.
int find_edge(const ShapeGraph& graph, int a, int b);

/// Edges incident to part p, ascending.
std::vector<int> edges_of_part(const ShapeGraph& graph, int p);

/// |A_lk| of the session shape for relation (label_a, label_b) (either order).
int count_edges(const SessionShape& shape, int label_a, int label_b);

/// Per relation of the collection, the sum and number of the session shape's current edge
/// parameters (for BestFitIndex::encode, eq. 4.11–4.12).
std::vector<RelationTally> session_tallies(const SessionShape& shape, const CollectionContext& ctx);

/// Select the edge between parts p and q (the pick's order matters, see EdgeSelection).
/// @throws UsageError when a part index is out of range or the parts are not adjacent.
EdgeSelection select_edge(const SessionShape& shape, int p, int q);

/// Resolve a part reference: a part index ("3") or a label name. A label name resolves to the
/// parts carrying that label; see select_edge(shape, ctx, a, b).
std::vector<int> resolve_parts(const SessionShape& shape, const CollectionContext& ctx,
                               const std::string& ref);

/// Select an edge by part references (indices or label names, e.g. "legs", "seat"). When names
/// match several adjacent pairs, the pairs must be equivalent under symmetric propagation (all
/// first parts in one symmetry group, all second parts in one): the lowest edge is taken.
/// @throws UsageError for unknown references, non-adjacent parts or an ambiguous choice.
EdgeSelection select_edge(const SessionShape& shape, const CollectionContext& ctx,
                          const std::string& p, const std::string& q);

/// Describe part p as "3 (legs)".
std::string part_description(const SessionShape& shape, const CollectionContext& ctx, int p);

}  // namespace partsynth

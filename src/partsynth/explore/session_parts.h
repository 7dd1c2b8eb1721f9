#pragma once
/// Structural changes of a session shape shared by the part edits (§4.4.2) and the exchange
/// (§4.5): removing parts, appending a part, adding an adjacency edge.
#include <optional>
#include <string>
#include <vector>

#include "partsynth/explore/session_shape.h"

namespace partsynth {

/// What a part edit did (indices of parts before the edit for removed parts, after it for
/// added ones).
struct PartEdit {
  std::vector<int> removed_parts;
  std::vector<int> added_parts;
  std::vector<int> added_edges;
  int removed_edges = 0;
  std::vector<std::string> notices;
};

/// Remove `parts` (with their faces, their edges and symmetry edges; unused vertices are
/// dropped). Returns the map old part index → new index (−1 for removed parts). Per-edge and
/// per-part data of the remaining parts are kept (edits included).
std::vector<int> remove_parts(SessionShape& shape, std::vector<int> parts);

/// Append a part: `mesh` (its own vertices and faces), label, origin, per-face provenance
/// (#F of mesh) and OBB. The part gets a new component id and no edges. Returns its index.
int append_part(SessionShape& shape, const Mesh& mesh, int label, const PartOrigin& origin,
                const std::vector<FaceSource>& provenance, const Obb& obb);

/// Add the adjacency edge between parts a and b (different labels) with `contact`, stored with
/// label(p) < label(q) and the normal pointing from q toward p (graph/contact_frame.h), and set
/// its features and parameters from the geometry (reset_edge). Returns the edge index.
int add_edge(SessionShape& shape, const CollectionContext& ctx, int a, int b, Contact contact,
             AdjacencyKind kind);

/// Reverse the stored orientation of edge e (swap p and q, flip the contact normal keeping the
/// frame right-handed). Callers reset the edge afterwards.
void flip_edge(SessionShape& shape, int e);

/// Check that changing |A_lk| of the relation (label_a, label_b) by `delta` keeps it in the
/// collection's [A_min, A_max] (thesis §4.4.2). `what` names the edit in the message.
/// Relations that do not occur in the collection are not limited (a notice is added).
/// @throws UsageError when the count would leave the range.
void check_edge_count(const SessionShape& shape, const CollectionContext& ctx, int label_a,
                      int label_b, int delta, const std::string& what,
                      std::vector<std::string>* notices = nullptr);

/// The bounding-box diagonal of the faces in use.
double mesh_diagonal(const Mesh& mesh);

}  // namespace partsynth

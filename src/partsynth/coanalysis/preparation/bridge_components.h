#pragma once
/// The proximity graph between the connected components of a mesh (preparation step 5): extra
/// vertex–vertex edges, weighted by their Euclidean length, that join separate pieces (a leg
/// modelled as its own mesh, a seat made of slats, a polygon soup) so that geodesic features —
/// AGD, Shape Context, base distance — are defined over the whole shape. docs/PREPARATION.md.
#include <vector>

#include "partsynth/core/mesh.h"
#include "partsynth/geometry/mesh_geodesics.h"

namespace partsynth {

struct BridgeStats {
  int components = 0;  ///< connected components over mesh edges (vertices used by faces)
  int bridges = 0;     ///< edges joining two groups not yet connected (components − 1 when > 0)
  int touching = 0;    ///< extra edges between coincident vertices (closer than 1e-6 × diagonal)
  double largest = 0;  ///< longest joining edge, model units
};

/// The bridge edges of `mesh`:
///  - every pair of vertices of different components closer than 1e-6 of the bounding-box
///    diagonal among each vertex's 16 nearest neighbours (unwelded seams: treated as welded);
///  - the minimum spanning forest of the components over the 16-nearest-neighbour candidate
///    pairs (Kruskal, edge length = Euclidean distance: the path "jumps through the air"
///    across the gap between touching parts);
///  - any group still separate is joined to the largest group by its closest vertex pair.
/// With these edges every face vertex is reachable from every other. Deterministic.
/// Precondition: a valid mesh (indices in range).
std::vector<GraphEdge> bridge_components(const Mesh& mesh, BridgeStats* stats = nullptr);

}  // namespace partsynth

#pragma once
/// Approximate contact between two parts from their OBBs (thesis §4.4.2: the contact of a new,
/// copied part).
#include <Eigen/Core>
#include <vector>

#include "partsynth/geometry/obb.h"
#include "partsynth/graph/shape_graph.h"

namespace partsynth {

/// The points where the 12 edges of box a cross the 6 face rectangles of box b, and vice versa
/// (thesis §4.4.2: "we intersect the edges of the OBB of p′ with the planes of the OBB of q and
/// vice versa"). A crossing counts when it lies on the face rectangle (within `tolerance`, a
/// fraction of the smaller box diameter); crossings of infinite planes outside the faces would
/// not describe a contact. Duplicates (closer than the tolerance) are merged.
std::vector<Eigen::Vector3d> obb_edge_face_crossings(const Obb& a, const Obb& b,
                                                     double tolerance = 1e-9);

/// Contact of the pair (p, q) from obb_edge_face_crossings(p, q) treated as boundary vertices
/// (graph/contact_frame.h; the normal points from q toward p). Returns false (and leaves `out`
/// alone) when there are fewer than 3 crossing points.
bool contact_from_obbs(const Obb& obb_p, const Obb& obb_q, Contact& out, int* num_points = nullptr);

}  // namespace partsynth

#pragma once
/// Exact OBB–OBB overlap by the separating-axis theorem (Gottschalk, Lin, Manocha 1996), used by
/// the OBB-tree intersection test of thesis §4.3.1.
#include "partsynth/geometry/obb.h"

namespace partsynth {

/// Which separating axis obb_separating_axis found.
/// -1: none (the boxes overlap); 0–2: axis k of box a; 3–5: axis k−3 of box b;
/// 6–14: cross product a.axes.col(i) × b.axes.col(j) with index 6 + 3·i + j.
/// Axes are tried in that order and the first separating one is returned.
int obb_separating_axis(const Obb& a, const Obb& b, double margin = 0.0);

/// True when the boxes, each grown by `margin` (>= 0, length units) along every axis, overlap or
/// touch (thesis §4.3.1 node test). Two boxes whose gap is at most 2·margin overlap; use
/// margin = gap/2 for "nearly touching" tests. Tests the 15 axes of Gottschalk et al.; 1e-6 is
/// added to every |R_ij| so that near-parallel edge pairs (whose cross product is ~0) cannot
/// separate by rounding, which makes the test slightly conservative (it may report boxes
/// separated by < 1e-6 times their size as overlapping, never the reverse).
/// @throws PreconditionError when margin < 0 or is not finite.
bool obbs_overlap(const Obb& a, const Obb& b, double margin = 0.0);

}  // namespace partsynth

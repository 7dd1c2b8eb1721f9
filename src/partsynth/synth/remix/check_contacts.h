#pragma once
/// Plausibility check "contacts closed": every adjacency of a remixed shape is a real contact.
#include "partsynth/synth/remix/check_result.h"
#include "partsynth/synth/remix/part_layout.h"

namespace partsynth {

/// The gap between parts a and b: 0 when a triangle of one meets a triangle of the other (OBB
/// trees + Möller's test), else the smallest distance from a vertex of either part to the faces
/// of the other (exact branch-and-bound, surface_gap). Absolute length units.
double part_gap(const PartLayout& layout, int a, int b);

/// "contacts": value = the largest part_gap over the adjacent pairs, relative to the shape's
/// diagonal; passes when <= max_gap (the exchange report's bound: 1 % of the diagonal). detail:
/// [[a, b, gap], ...] per adjacent pair.
CheckResult check_contacts(const PartLayout& layout, double max_gap);

}  // namespace partsynth

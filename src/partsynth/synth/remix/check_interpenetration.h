#pragma once
/// Plausibility check "no interpenetration": parts that are not adjacent do not cut into each
/// other (an exchanged leg through a stretcher, a back through an arm).
#include "partsynth/synth/remix/check_result.h"
#include "partsynth/synth/remix/part_layout.h"

namespace partsynth {

/// Total length of the segments where triangles of part a cross triangles of part b (OBB-tree
/// descent + Möller's test, thesis §4.3.1); 0 when they do not meet. Absolute length units.
double intersection_length(const PartLayout& layout, int a, int b);

/// "interpenetration": value = the sum of intersection_length over every pair of parts that is
/// not adjacent, relative to the shape's diagonal; passes when <= max_length (0 by default: no
/// crossing at all). detail: [[a, b, length], ...] for the pairs that cross.
CheckResult check_interpenetration(const PartLayout& layout, double max_length);

}  // namespace partsynth

#pragma once
/// Plausibility check "symmetry kept": parts that were symmetric in the shape a remix started from
/// (the symmetry edges the exchanges carried over, thesis §4.5 "to keep symmetry between parts")
/// are still symmetric in the result, found again by the symmetry detection of thesis §4.3.1.
#include "partsynth/graph/graph_options.h"
#include "partsynth/synth/remix/check_result.h"
#include "partsynth/synth/remix/part_layout.h"

namespace partsynth {

/// "symmetry": find_symmetry over the result's parts (OBBs recomputed from their vertices),
/// transitively closed into groups; value = the number of the layout's symmetric pairs whose two
/// parts are no longer in one group; passes when <= max_lost (0 by default). detail:
/// {"expected", "lost": [[a, b], ...]}.
CheckResult check_symmetry(const PartLayout& layout, const GraphOptions& options, int max_lost);

}  // namespace partsynth

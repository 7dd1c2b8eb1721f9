#pragma once
/// Turning a clean generated shape into a repository-like model (`partsynth sample --messy`):
/// the defects of messy_defects.h applied in a fixed order, each from its own random stream.
#include <cstdint>

#include "partsynth/core/shape.h"
#include "partsynth/sample/messy_defects.h"
#include "partsynth/sample/messy_options.h"

namespace partsynth::sample {

/// The messy version of `clean` (a generated shape: labels and components per face). Defects
/// run in the order of all_defects() — missing and extra parts, split, small parts, internal
/// faces, slivers, dense patches, fins, double-sided faces, seams, flips, transform — each only
/// when options.has(it), at messy_intensity(options.level), drawing from a stream derived from
/// `stream` and the defect (so turning one defect off leaves the others' draws unchanged).
/// Every output face has the label of the clean face it came from or of the part it is
/// attached to; a label present in `clean` stays present. Same inputs, bit-identical output.
/// Level 0 returns `clean` unchanged. `report` (optional) receives what was done.
Shape make_messy(const Shape& clean, const MessyOptions& options, uint64_t stream,
                 MessyReport* report = nullptr);

}  // namespace partsynth::sample

// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include <vector>

#include "partsynth/sample/messy_defects.h"

namespace partsynth::sample {

void remove_missing_part(MessyMesh& m, Rng& rng, const MessyIntensity& in, MessyReport& r) {
  if (!rng.chance(in.missing_part_probability)) return;
  const std::vector<std::vector<int>> repeated = repeated_label_components(m);
  if (repeated.empty()) return;
  const auto& comps =
      repeated[static_cast<size_t>(rng.integer(0, static_cast<int>(repeated.size()) - 1))];
  m.removed[static_cast<size_t>(
      comps[static_cast<size_t>(rng.integer(0, static_cast<int>(comps.size()) - 1))])] = 1;
  r.counts["missing-parts"] += 1;
}

}  // namespace partsynth::sample

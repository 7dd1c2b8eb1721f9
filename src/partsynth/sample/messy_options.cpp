// Tested by tests/sample/messy_test.cpp (defect names and levels).
#include "partsynth/sample/messy_options.h"

#include <algorithm>

#include "partsynth/core/error.h"

namespace partsynth::sample {

const std::vector<Defect>& all_defects() {
  static const std::vector<Defect> d{
      Defect::missing_parts, Defect::extra_parts, Defect::split, Defect::small_parts,
      Defect::internal,      Defect::slivers,     Defect::dense, Defect::non_manifold,
      Defect::double_sided,  Defect::seams,       Defect::flip,  Defect::transform};
  return d;
}

std::string defect_name(Defect d) {
  switch (d) {
    case Defect::split:
      return "split";
    case Defect::small_parts:
      return "small-parts";
    case Defect::seams:
      return "seams";
    case Defect::flip:
      return "flip";
    case Defect::internal:
      return "internal";
    case Defect::double_sided:
      return "double-sided";
    case Defect::non_manifold:
      return "non-manifold";
    case Defect::slivers:
      return "slivers";
    case Defect::dense:
      return "dense";
    case Defect::transform:
      return "transform";
    case Defect::extra_parts:
      return "extra-parts";
    case Defect::missing_parts:
      return "missing-parts";
  }
  return "unknown";
}

std::string defect_description(Defect d) {
  switch (d) {
    case Defect::split:
      return "parts cut into 2..N separate components along their longest axis";
    case Defect::small_parts:
      return "bolts and caps on part surfaces, glides under parts on the ground";
    case Defect::seams:
      return "unwelded planar seams and polygon-soup components (duplicated vertices)";
    case Defect::flip:
      return "single faces and whole components with reversed winding";
    case Defect::internal:
      return "hidden inner copies of face patches inside parts";
    case Defect::double_sided:
      return "faces repeated with the opposite winding on the same vertices";
    case Defect::non_manifold:
      return "fins: a third face on existing edges";
    case Defect::slivers:
      return "edges split into fans of long thin triangles";
    case Defect::dense:
      return "patches subdivided twice, T-junctions at their border";
    case Defect::transform:
      return "random uniform scale and a small rotation about the up axis";
    case Defect::extra_parts:
      return "a copy of a repeated part placed between two of them";
    case Defect::missing_parts:
      return "one part of a label with several parts removed";
  }
  return "";
}

std::vector<Defect> parse_defects(std::string_view list) {
  std::vector<Defect> out;
  if (list == "all") return all_defects();
  size_t at = 0;
  while (at <= list.size()) {
    const size_t comma = std::min(list.find(',', at), list.size());
    const std::string_view name = list.substr(at, comma - at);
    bool found = false;
    for (Defect d : all_defects())
      if (name == defect_name(d)) {
        if (std::find(out.begin(), out.end(), d) == out.end()) out.push_back(d);
        found = true;
      }
    if (!found) {
      std::string names;
      for (Defect d : all_defects()) names += (names.empty() ? "" : ", ") + defect_name(d);
      throw UsageError("unknown defect '" + std::string(name) + "' (expected all or " + names +
                       ")");
    }
    at = comma + 1;
  }
  return out;
}

MessyIntensity messy_intensity(int level) {
  // Fields in declaration order: split p, pieces; bolts min, max, glide p; seam p, soup p;
  // flip face share, flip component p; internal p, double-sided share, fins; sliver share,
  // dense patches; scale max, rotation max; extra part p, missing part p.
  static const MessyIntensity levels[4] = {
      {},
      {0.3, 3, 1, 4, 0.3, 0.2, 0.1, 0.005, 0.1, 0.05, 0.01, 1, 0.01, 1, 1.5, 0.1, 0.05, 0.05},
      {0.6, 4, 3, 10, 0.6, 0.4, 0.25, 0.02, 0.2, 0.15, 0.03, 4, 0.03, 2, 3, 0.26, 0.15, 0.15},
      {0.9, 6, 8, 24, 1.0, 0.7, 0.5, 0.08, 0.4, 0.3, 0.08, 12, 0.08, 4, 10, 0.52, 0.3, 0.3}};
  if (level < 0 || level > 3)
    throw UsageError("messy level must be 0, 1, 2 or 3, got " + std::to_string(level));
  return levels[level];
}

bool MessyOptions::has(Defect d) const {
  if (!active()) return false;
  return defects.empty() || std::find(defects.begin(), defects.end(), d) != defects.end();
}

}  // namespace partsynth::sample

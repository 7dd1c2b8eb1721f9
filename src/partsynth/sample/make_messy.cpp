// Tested by tests/sample/messy_test.cpp (every defect on the sample families).
#include "partsynth/sample/make_messy.h"

namespace partsynth::sample {
namespace {

DefectStep* defect_step(Defect d) {
  switch (d) {
    case Defect::missing_parts:
      return remove_missing_part;
    case Defect::extra_parts:
      return add_extra_part;
    case Defect::split:
      return split_parts;
    case Defect::small_parts:
      return add_small_parts;
    case Defect::internal:
      return add_internal_faces;
    case Defect::slivers:
      return split_sliver_edges;
    case Defect::dense:
      return subdivide_dense_patches;
    case Defect::non_manifold:
      return add_fins;
    case Defect::double_sided:
      return add_double_sided_faces;
    case Defect::seams:
      return unweld_seams;
    case Defect::flip:
      return flip_windings;
    case Defect::transform:
      return transform_shape;
  }
  return nullptr;
}

}  // namespace

Shape make_messy(const Shape& clean, const MessyOptions& options, uint64_t stream,
                 MessyReport* report) {
  MessyReport rep;
  if (!options.active()) {
    if (report) *report = rep;
    return clean;
  }
  const MessyIntensity in = messy_intensity(options.level);
  MessyMesh m = to_messy_mesh(clean);
  uint64_t tag = 0;
  for (Defect d : all_defects()) {
    ++tag;
    Rng rng(mix64(stream ^ (tag * 0x9E3779B97F4A7C15ull)));
    if (options.has(d)) defect_step(d)(m, rng, in, rep);
  }
  Shape out = to_shape(m, clean.name);
  out.source_path = clean.source_path;
  if (report) *report = rep;
  return out;
}

}  // namespace partsynth::sample

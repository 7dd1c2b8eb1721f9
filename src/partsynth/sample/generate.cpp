#include "partsynth/sample/generate.h"

#include <cstdio>

#include "partsynth/core/error.h"
#include "partsynth/sample/airplanes.h"
#include "partsynth/sample/candelabra.h"
#include "partsynth/sample/chairs.h"
#include "partsynth/sample/make_messy.h"
#include "partsynth/sample/rng.h"
#include "partsynth/sample/vases.h"

namespace partsynth::sample {

namespace {

/// Fixed per-family stream tags (not the enum values, so reordering the enum changes nothing).
uint64_t family_tag(Family f) {
  switch (f) {
    case Family::chairs:
      return 0xC4A1;
    case Family::vases:
      return 0x7A5E;
    case Family::candelabra:
      return 0xCA9D;
    case Family::airplanes:
      return 0xA1E0;
  }
  return 0;
}

const std::vector<std::string>& label_names(Family f) {
  switch (f) {
    case Family::chairs:
      return chair_label_names();
    case Family::vases:
      return vase_label_names();
    case Family::candelabra:
      return candelabra_label_names();
    case Family::airplanes:
      return airplane_label_names();
  }
  throw PreconditionError("sample: unknown family");
}

void check_index(int index) {
  if (index < 0) throw UsageError("sample: shape index must be >= 0, got " + std::to_string(index));
}

}  // namespace

const std::vector<Family>& all_families() {
  static const std::vector<Family> f{Family::chairs, Family::vases, Family::candelabra,
                                     Family::airplanes};
  return f;
}

std::optional<Family> parse_family(std::string_view name) {
  for (Family f : all_families())
    if (name == family_name(f)) return f;
  return std::nullopt;
}

std::string family_name(Family family) {
  switch (family) {
    case Family::chairs:
      return "chairs";
    case Family::vases:
      return "vases";
    case Family::candelabra:
      return "candelabra";
    case Family::airplanes:
      return "airplanes";
  }
  return "unknown";
}

int default_count(Family family) {
  switch (family) {
    case Family::chairs:
      return 400;
    case Family::vases:
      return 300;
    case Family::candelabra:
      return 28;
    case Family::airplanes:
      return 15;
  }
  return 0;
}

LabelSet family_labels(Family family) {
  LabelSet s;
  for (const auto& n : label_names(family)) s.add(n);
  return s;
}

std::string shape_name(Family family, int index) {
  char digits[16];
  std::snprintf(digits, sizeof digits, "%04d", index);
  return family_name(family) + "_" + digits;
}

int checked_count(Family family, const SampleOptions& options) {
  if (options.count < -1)
    throw UsageError("sample: count must be >= 0 (or -1 for the default), got " +
                     std::to_string(options.count));
  if (options.resolution < 6)
    throw UsageError("sample: resolution must be >= 6, got " + std::to_string(options.resolution));
  if (options.messy.level != 0) messy_intensity(options.messy.level);  // validates the level
  return options.count == -1 ? default_count(family) : options.count;
}

Shape generate_collection_shape(Family family, const SampleOptions& options, const LabelSet& labels,
                                int index) {
  return options.messy.active()
             ? generate_messy_shape(family, options.seed, index, options.resolution, labels,
                                    options.messy)
             : generate_shape(family, options.seed, index, options.resolution, labels);
}

Collection generate_collection(Family family, const SampleOptions& options) {
  const int count = checked_count(family, options);
  Collection c;
  c.family = family_name(family);
  c.labels = family_labels(family);
  c.shapes.reserve(count);
  for (int i = 0; i < count; ++i)
    c.shapes.push_back(generate_collection_shape(family, options, c.labels, i));
  return c;
}

Shape generate_shape(Family family, uint64_t seed, int index, int resolution,
                     const LabelSet& labels) {
  check_index(index);
  if (resolution < 6)
    throw UsageError("sample: resolution must be >= 6, got " + std::to_string(resolution));
  for (const auto& n : label_names(family))
    if (!labels.find(n))
      throw UsageError("sample: label set lacks '" + n + "' needed by " + family_name(family));
  Rng rng = shape_rng(seed, family_tag(family), static_cast<uint64_t>(index));
  const std::string name = shape_name(family, index);
  switch (family) {
    case Family::chairs:
      return build_chair(draw_chair(rng), resolution, labels, name);
    case Family::vases:
      return build_vase(draw_vase(rng), resolution, labels, name);
    case Family::candelabra:
      return build_candelabrum(draw_candelabrum(rng), resolution, labels, name);
    case Family::airplanes:
      return build_airplane(draw_airplane(rng), resolution, labels, name);
  }
  throw PreconditionError("sample: unknown family");
}

Shape generate_messy_shape(Family family, uint64_t seed, int index, int resolution,
                           const LabelSet& labels, const MessyOptions& messy) {
  const Shape clean = generate_shape(family, seed, index, resolution, labels);
  // Its own stream: a different tag from the design stream of the same shape.
  Rng rng = shape_rng(seed, family_tag(family) ^ 0x3E55D0000ull, static_cast<uint64_t>(index));
  return make_messy(clean, messy, rng.next());
}

std::map<std::string, double> design_parameters(Family family, uint64_t seed, int index) {
  check_index(index);
  Rng rng = shape_rng(seed, family_tag(family), static_cast<uint64_t>(index));
  switch (family) {
    case Family::chairs:
      return chair_parameters(draw_chair(rng));
    case Family::vases:
      return vase_parameters(draw_vase(rng));
    case Family::candelabra:
      return candelabrum_parameters(draw_candelabrum(rng));
    case Family::airplanes:
      return airplane_parameters(draw_airplane(rng));
  }
  throw PreconditionError("sample: unknown family");
}

}  // namespace partsynth::sample

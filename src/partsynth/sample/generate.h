#pragma once
/// Built-in sample collections: deterministic, seeded, labelled part-based families modelled on the
/// thesis's datasets (chairs, vases, candelabra, airplanes; thesis ch. 6 and Appendix B).
/// docs/SAMPLE.md describes every family's parts, labels, design parameters and the correlations
/// that an analysis of the generated collections should find.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "partsynth/core/collection.h"
#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"
#include "partsynth/sample/messy_options.h"

namespace partsynth::sample {

enum class Family { chairs, vases, candelabra, airplanes };

/// All families, in declaration order.
const std::vector<Family>& all_families();

/// The family called `name` ("chairs", "vases", "candelabra", "airplanes"), or nullopt.
std::optional<Family> parse_family(std::string_view name);

/// The family's name as accepted by parse_family.
std::string family_name(Family family);

/// Collection size of the thesis's dataset: 400 chairs, 300 vases, 28 candelabra, 15 airplanes.
int default_count(Family family);

/// The family's collection-wide labels in their fixed order (colors from the default palette):
/// chairs: back, seat, legs, arm; vases: body, neck, base, handle;
/// candelabra: base, candle, flame, handle; airplanes: fuselage, wing, stabilizer, engine, wheel.
LabelSet family_labels(Family family);

/// Name of shape `index` of a generated collection: "<family>_<index zero-padded to 4 digits>".
std::string shape_name(Family family, int index);

struct SampleOptions {
  int count = -1;       ///< number of shapes; -1 = default_count(family)
  uint64_t seed = 1;    ///< collection seed
  int resolution = 24;  ///< segments around curved parts (>= 6)
  /// Repository-model defects applied to every shape (level 0 = clean; make_messy.h).
  MessyOptions messy{};
};

/// Generate `count` shapes named shape_name(family, i) for i = 0..count-1, with the family's
/// collection-wide LabelSet, per-face labels and per-face components (each part one component,
/// component_names like "seat", "leg_2"). Throws UsageError for count < -1 or resolution < 6.
Collection generate_collection(Family family, const SampleOptions& options);

/// The number of shapes generate_collection makes for `options` (default_count for -1), after
/// the same checks (UsageError for count < -1, resolution < 6 or an unknown messy level).
int checked_count(Family family, const SampleOptions& options);

/// Shape `index` of generate_collection(family, options) alone, with labels indexing `labels`
/// (family_labels): one shape at a time, for writers that hold one shape in memory.
Shape generate_collection_shape(Family family, const SampleOptions& options, const LabelSet& labels,
                                int index);

/// Shape `index` of the seeded sequence (what generate_collection puts at position `index`), with
/// face labels indexing `labels`, which must contain the family's label names (UsageError
/// otherwise). The same (family, seed, index, resolution) gives a bit-identical mesh on every run:
/// all randomness comes from a per-shape SplitMix64 stream, never from <random> distributions.
Shape generate_shape(Family family, uint64_t seed, int index, int resolution,
                     const LabelSet& labels);

/// generate_shape followed by make_messy with the shape's own defect stream (independent of
/// the design stream: the messy shape i is a messy version of the clean shape i).
Shape generate_messy_shape(Family family, uint64_t seed, int index, int resolution,
                           const LabelSet& labels, const MessyOptions& messy);

/// The design parameters drawn for shape `index` (seat width, leg spread, handle count, …) as
/// name -> value, independent of the resolution; docs/SAMPLE.md lists them per family.
std::map<std::string, double> design_parameters(Family family, uint64_t seed, int index);

}  // namespace partsynth::sample

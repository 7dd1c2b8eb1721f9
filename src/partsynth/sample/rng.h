#pragma once
/// A small deterministic pseudo-random generator for the sample collections.
///
/// The standard library's distributions (std::uniform_real_distribution, std::normal_distribution
/// …) are implementation-defined and differ between libstdc++/libc++ versions, so the generator
/// draws everything from SplitMix64 with its own, fully specified conversions: the same seed gives
/// the same sequence of doubles on every platform with IEEE-754 doubles.
#include <cstdint>
#include <initializer_list>

namespace partsynth::sample {

/// The SplitMix64 finalizer: a bijective avalanche mix of 64 bits.
uint64_t mix64(uint64_t x);

/// SplitMix64 stream with uniform, integer, Bernoulli, normal and weighted-choice draws.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}

  /// Next raw 64-bit value.
  uint64_t next();
  /// Uniform double in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform double in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [lo, hi] (inclusive); requires lo <= hi.
  int integer(int lo, int hi);
  /// True with probability p.
  bool chance(double p);
  /// Normal(mean, sd) by Box–Muller (one value per call).
  double normal(double mean, double sd);
  /// Index i with probability weights[i] / sum(weights); weights must be >= 0 with a positive sum.
  int pick(std::initializer_list<double> weights);

 private:
  uint64_t state_;
};

/// The generator for shape `index` of family `family_tag` under collection seed `seed`: every shape
/// gets its own independent stream, so shape i can be generated without generating shapes 0..i-1.
Rng shape_rng(uint64_t seed, uint64_t family_tag, uint64_t index);

}  // namespace partsynth::sample

// Tested by tests/sample/primitives_test.cpp (seeded shapes are reproducible).
#include "partsynth/sample/rng.h"

#include <cmath>
#include <numbers>

namespace partsynth::sample {

uint64_t mix64(uint64_t x) {
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

uint64_t Rng::next() {
  state_ += 0x9E3779B97F4A7C15ull;
  return mix64(state_);
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

int Rng::integer(int lo, int hi) {
  const uint64_t span = static_cast<uint64_t>(static_cast<int64_t>(hi) - lo) + 1;
  return static_cast<int>(lo + static_cast<int64_t>(next() % span));
}

bool Rng::chance(double p) { return uniform() < p; }

double Rng::normal(double mean, double sd) {
  // 1 - uniform() is in (0, 1], so the logarithm is finite.
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

int Rng::pick(std::initializer_list<double> weights) {
  double total = 0;
  for (double w : weights) total += w;
  double u = uniform() * total;
  int i = 0;
  for (double w : weights) {
    if (u < w) return i;
    u -= w;
    ++i;
  }
  return static_cast<int>(weights.size()) - 1;  // rounding: the last bucket
}

Rng shape_rng(uint64_t seed, uint64_t family_tag, uint64_t index) {
  uint64_t s = mix64(seed ^ 0x5A17E5A17E5A17E5ull);
  s = mix64(s ^ (family_tag * 0xD6E8FEB86659FD93ull));
  s = mix64(s ^ ((index + 1) * 0x9E3779B97F4A7C15ull));
  return Rng(s);
}

}  // namespace partsynth::sample

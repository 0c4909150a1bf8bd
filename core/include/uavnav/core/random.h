#pragma once
/**
 * @file
 * The portable random draws every module uses: the same sequence with every standard
 * library (no std::*_distribution), from an explicit, seeded generator (STYLE "Data and state").
 */

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>

namespace uavnav::core {

/** Uniform double in [0, 1) from the top 53 bits of a 64-bit draw. */
inline double UnitFromBits(uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/** Uniform double in [0, 1) from any 64-bit generator (`gen()` returns uint64_t). */
template <typename Generator>
double UniformUnit(Generator& gen) {
  return UnitFromBits(gen());
}

/** Uniform integer in [0, n) from any 64-bit generator, by rejection (no modulo bias); n > 0. */
template <typename Generator>
uint64_t UniformIndex(Generator& gen, uint64_t n) {
  // Rejection sampling on the top of the range keeps every residue equally likely.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x = gen();
  while (x >= limit) x = gen();
  return x % n;
}

/** The SplitMix64 output function (Steele et al. 2014) of a 64-bit state. */
inline uint64_t SplitMix64Finalize(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/**
 * SplitMix64 hash: derives independent seeds (one per episode, per planner, per stream) from a
 * base seed: the `stream + 1`-th SplitMix64 output after state `seed`.
 */
inline uint64_t MixSeed(uint64_t seed, uint64_t stream) {
  return SplitMix64Finalize(seed + 0x9E3779B97F4A7C15ULL * (stream + 1));
}

/**
 * A seeded pseudo-random generator (std::mt19937_64) with the few draws the library needs.
 *
 * The draws are written out here instead of using std::*_distribution so that the sequence is
 * the same with every standard library, and so that the whole state is the engine state (no
 * hidden cached normal): SaveState()/LoadState() then restore a generator exactly.
 */
class Rng {
 public:
  /** Creates a generator whose sequence is determined by `seed` alone. */
  explicit Rng(uint64_t seed = 0) : engine_(seed) {}

  /** Next raw 64-bit draw. */
  uint64_t NextU64() { return engine_(); }

  /** Uniform double in [0, 1) with 53 random bits. */
  double Uniform() { return UniformUnit(engine_); }

  /** Uniform double in [lo, hi). */
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

  /** Uniform integer in [0, n) without modulo bias; n must be > 0. */
  uint64_t UniformInt(uint64_t n) { return UniformIndex(engine_, n); }

  /** Standard normal draw (Box-Muller; one of the pair is discarded so no state is cached). */
  double Normal() {
    const double u1 = 1.0 - Uniform();  // in (0, 1]: log(u1) is finite
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  /**
   * Fills out[0..n) with standard normal draws, using both values of each Box-Muller pair
   * (half the transcendental calls of n Normal() calls; nothing is cached between calls).
   */
  template <typename T>
  void FillNormal(T* out, size_t n) {
    size_t i = 0;
    for (; i + 1 < n; i += 2) {
      const double r = std::sqrt(-2.0 * std::log(1.0 - Uniform()));
      const double angle = 6.283185307179586 * Uniform();
      out[i] = static_cast<T>(r * std::cos(angle));
      out[i + 1] = static_cast<T>(r * std::sin(angle));
    }
    if (i < n) out[i] = static_cast<T>(Normal());
  }

  /** Normal draw with the given mean and standard deviation. */
  double Normal(double mean, double stddev) { return mean + stddev * Normal(); }

  /** The engine state as text (the standard's portable representation). */
  std::string SaveState() const;

  /**
   * Restores a state written by SaveState().
   * @throws std::invalid_argument when `state` is not a valid engine state.
   */
  void LoadState(const std::string& state);

  /** Equality of the full engine state. */
  bool operator==(const Rng& other) const { return engine_ == other.engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace uavnav::core

#pragma once
/** @file Internal: the layout generator's portable random stream (SplitMix64). */

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

#include "uavnav/core/random.h"
#include "uavnav/geometry/layout.h"

namespace uavnav::geometry::internal {

// One SplitMix64 step from state z (core::MixSeed's first stream).
inline uint64_t Mix64(uint64_t z) { return core::MixSeed(z, 0); }

// SplitMix64 (Steele et al. 2014): fully specified integer arithmetic, the same everywhere.
class LayoutRng {
 public:
  LayoutRng(uint64_t salt, uint64_t index) : state_(Mix64(Mix64(salt) ^ Mix64(~index))) {}

  uint64_t Next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return core::SplitMix64Finalize(state_);
  }
  uint64_t operator()() { return Next(); }
  // [0, 1) from the top 53 bits.
  double Unit() { return core::UniformUnit(*this); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  double Uniform(const Range& r) { return Uniform(r.min, r.max); }
  // Uniform integer in [0, n), by rejection (unbiased).
  uint64_t Index(uint64_t n) { return core::UniformIndex(*this, n); }
  int Int(const IntRange& r) {
    return r.min + static_cast<int>(Index(static_cast<uint64_t>(r.max - r.min) + 1));
  }
  Eigen::Vector3d Box(const BoxRange& b) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = Uniform(b.min[i], b.max[i]);
    return v;
  }
  // x >= 0 rounded stochastically: floor(x) plus one with probability frac(x) (unbiased).
  int RoundStochastically(double x) {
    const double whole = std::floor(x);
    return static_cast<int>(whole) + (Unit() < x - whole ? 1 : 0);
  }

 private:
  uint64_t state_;
};

}  // namespace uavnav::geometry::internal

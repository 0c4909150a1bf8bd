#include "uavnav/core/random.h"

#include <catch2/catch.hpp>

namespace uavnav::core {
namespace {

// The formulas the modules used before they shared core (the truth the shared code must equal
// bit for bit: shipped checkpoints and every recorded figure depend on these streams).
double OldUniform(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

uint32_t OldPlanningMixSeed(uint32_t seed, uint32_t stream) {
  uint64_t z = (static_cast<uint64_t>(seed) << 32 | stream) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const auto out = static_cast<uint32_t>(z);
  return out == 0 ? 1u : out;
}

TEST_CASE("UniformUnit equals the top-53-bit draw and stays in [0, 1)", "[core]") {
  std::mt19937_64 a(42), b(42);
  for (int i = 0; i < 1000; ++i) {
    const double u = UniformUnit(a);
    CHECK(u == OldUniform(b));
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
  }
  CHECK(UnitFromBits(~0ull) < 1.0);
  CHECK(UnitFromBits(0) == 0.0);
}

TEST_CASE("UniformIndex is the unbiased rejection draw", "[core]") {
  std::mt19937_64 a(7), b(7);
  for (uint64_t n : {1ull, 2ull, 3ull, 10ull, 1000ull, (1ull << 63) + 1}) {
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t x;
    do {
      x = b();
    } while (x >= limit);
    CHECK(UniformIndex(a, n) == x % n);
  }
}

TEST_CASE("MixSeed is SplitMix64 and reproduces the planning seeds", "[core]") {
  // SplitMix64 from state 0: the reference sequence's first output.
  CHECK(MixSeed(0, 0) == 0xE220A8397B1DCDAFull);
  CHECK(MixSeed(1, 0) != MixSeed(1, 1));
  for (uint32_t seed : {0u, 1u, 42u, 0xFFFFFFFFu}) {
    for (uint32_t stream : {0u, 1u, 2u, 10u, 100u}) {
      const auto mixed = static_cast<uint32_t>(MixSeed(static_cast<uint64_t>(seed) << 32 | stream, 0));
      CHECK((mixed == 0 ? 1u : mixed) == OldPlanningMixSeed(seed, stream));
    }
  }
}

TEST_CASE("Rng state round-trips and bad states are refused", "[core]") {
  Rng rng(5);
  rng.Uniform();
  Rng copy(0);
  copy.LoadState(rng.SaveState());
  CHECK(copy == rng);
  CHECK(copy.Normal() == rng.Normal());
  CHECK_THROWS_AS(copy.LoadState("not a state"), std::invalid_argument);
}

}  // namespace
}  // namespace uavnav::core

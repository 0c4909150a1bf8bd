#include "uavnav/geometry/episode_sample.h"

#include <algorithm>
#include <numeric>
#include <random>

#include "uavnav/core/random.h"

namespace uavnav::geometry {
using core::UniformIndex;
using core::UniformUnit;

namespace {

// The subset and phase draw (unchanged since before layouts: existing episodes stay the same).
EpisodeSample DrawSubsetAndPhases(const Scenario& scenario, uint64_t seed) {
  // Mix the seed so that neighbouring seeds give unrelated streams.
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), 0x5eedu};
  std::mt19937_64 rng(seq);
  const int pool = scenario.num_dynamic();
  const int count = scenario.active_dynamic_count();

  // Partial Fisher-Yates: the first `count` entries are a uniform random subset.
  std::vector<int> order(pool);
  std::iota(order.begin(), order.end(), 0);
  for (int i = 0; i < count; ++i) {
    const int j = i + static_cast<int>(UniformIndex(rng, static_cast<uint64_t>(pool - i)));
    std::swap(order[i], order[j]);
  }
  EpisodeSample sample;
  sample.active_dynamic.assign(order.begin(), order.begin() + count);
  std::sort(sample.active_dynamic.begin(), sample.active_dynamic.end());

  sample.phase_s.resize(pool);
  for (int j = 0; j < pool; ++j) {
    const Trajectory& trajectory = scenario.obstacles()[scenario.dynamic_index(j)].trajectory;
    const double u = UniformUnit(rng);  // drawn for every obstacle so streams stay aligned
    sample.phase_s[j] = scenario.episode().random_phase ? u * trajectory.period_s()
                                                        : trajectory.params().phase_s;
  }
  return sample;
}

}  // namespace

EpisodeSample SampleEpisode(const Scenario& scenario, uint64_t seed,
                            const LayoutPathCheck& path_check) {
  if (!scenario.has_layout()) return DrawSubsetAndPhases(scenario, seed);
  const uint64_t index = LayoutIndex(scenario, seed);
  return SampleEpisodeOn(SampleLayout(scenario, index, path_check), seed, index);
}

EpisodeSample SampleEpisodeOn(const std::shared_ptr<const Scenario>& layout, uint64_t seed,
                              uint64_t layout_index) {
  EpisodeSample sample = DrawSubsetAndPhases(*layout, seed);
  sample.layout = layout;
  sample.layout_index = layout_index;
  return sample;
}

EpisodeSample AllObstaclesSample(const Scenario& scenario) {
  EpisodeSample sample;
  for (int j = 0; j < scenario.num_dynamic(); ++j) {
    sample.active_dynamic.push_back(j);
    sample.phase_s.push_back(scenario.obstacles()[scenario.dynamic_index(j)].trajectory.params().phase_s);
  }
  return sample;
}

}  // namespace uavnav::geometry

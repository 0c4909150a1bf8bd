#pragma once
/** @file Which dynamic obstacles are active in an episode, and their phases. */

#include <cstdint>
#include <vector>

#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {

/** The per-episode draw. Indices refer to the dynamic pool (0 .. num_dynamic()-1). */
struct EpisodeSample {
  /** Active dynamic obstacles, ascending. */
  std::vector<int> active_dynamic;
  /** Phase offset in seconds for every dynamic obstacle of the pool (active or not). */
  std::vector<double> phase_s;
};

/**
 * Draws the active subset (scenario.episode().dynamic_count of the pool) and the phases
 * (uniform over each period when random_phase, else the file's phases) from `seed` alone.
 * Portable: uses its own integer-to-uniform mapping, not std:: distributions.
 */
EpisodeSample SampleEpisode(const Scenario& scenario, uint64_t seed);

/** Every obstacle of the file present, with the file's phases. */
EpisodeSample AllObstaclesSample(const Scenario& scenario);

}  // namespace uavnav::geometry

#pragma once
/**
 * @file
 * The per-episode draw: the layout (for a generator scenario), active subset, phases.
 */

#include <cstdint>
#include <memory>
#include <vector>

#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {

/** The per-episode draw. Indices refer to the dynamic pool (0 .. num_dynamic()-1) of the layout. */
struct EpisodeSample {
  /** Active dynamic obstacles, ascending. */
  std::vector<int> active_dynamic;
  /** Phase offset in seconds for every dynamic obstacle of the pool (active or not). */
  std::vector<double> phase_s;
  /**
   * The fixed scenario this episode flies when the scenario has a `layout:` section (the
   * generated layout, shared by every episode of that layout index); null for a fixed
   * scenario, whose own obstacles are flown. A World must be built on it (World::SetEpisode
   * refuses a sample of another layout).
   */
  std::shared_ptr<const Scenario> layout;
  /** LayoutIndex(scenario, seed): which layout (0 for a fixed scenario). */
  uint64_t layout_index = 0;
};

/**
 * Draws the episode `seed`: for a scenario with a layout section, first its layout
 * SampleLayout(scenario, LayoutIndex(scenario, seed), path_check); then, on that layout (or on
 * the fixed scenario), the active subset (episode.dynamic_count of the pool) and the phases
 * (uniform over each period when random_phase, else the file's phases) from `seed` alone.
 * Portable: own integer-to-uniform mappings, no std:: distributions. A fixed scenario ignores
 * path_check and gives the same draw as before layouts existed.
 * @throws what SampleLayout throws.
 */
EpisodeSample SampleEpisode(const Scenario& scenario, uint64_t seed,
                            const LayoutPathCheck& path_check = {});

/**
 * The subset and phase draw of episode `seed` on an already generated (or fixed) `layout`;
 * SampleEpisode = SampleLayout + this. Lets an env that keeps its current layout skip the
 * generation. The result's `layout` is `layout` when layout_index is given by the caller.
 */
EpisodeSample SampleEpisodeOn(const std::shared_ptr<const Scenario>& layout, uint64_t seed,
                              uint64_t layout_index);

/** Every obstacle of the file present, with the file's phases. */
EpisodeSample AllObstaclesSample(const Scenario& scenario);

}  // namespace uavnav::geometry

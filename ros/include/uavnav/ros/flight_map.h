#pragma once
/**
 * @file
 * The map a node flies: a scenario file's fixed scenario, or one layout of a generator.
 */

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "uavnav/geometry/scenario.h"

namespace uavnav::ros {

/**
 * The scenario file at `path` as a fixed scenario: itself, or for a generator (a `layout:`
 * section) the layout that episode `seed` flies (geometry::SampleEpisode with the planner's
 * path check, as UavNavEnv draws it).
 * @throws core::ConfigError for a bad file, or a generator without a seed ("<path>: seed: a
 *   scenario with a layout: section needs the episode seed of its layout").
 */
std::shared_ptr<const geometry::Scenario> LoadFlightMap(const std::string& path,
                                                        std::optional<uint64_t> seed);

}  // namespace uavnav::ros

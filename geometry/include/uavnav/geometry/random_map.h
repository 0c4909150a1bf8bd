#pragma once
/**
 * @file
 * Seeded maps of any size, for benchmarks and tests at scale (DESIGN §15): N static obstacles
 * and M moving ones over a square area of 0.5–1.4 km, with one mission across its middle.
 */

#include <cstdint>
#include <memory>
#include <string>

#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {

/** What RandomMapYaml draws. */
struct RandomMapSpec {
  /** Static obstacles: boxes, cylinders and spheres in turn (≥ 0). */
  int num_static = 100;
  /** Moving spheres, on circular, helix, lissajous, asymmetric, line_wave, vertical in turn. */
  int num_moving = 10;
  /**
   * Side of the square area, metres (> 0); 0 picks it from num_static: 500 + 900·√(N / 5000),
   * at most 1400 (500 m for 10 obstacles, 1.4 km for 5000).
   */
  double side_m = 0.0;
  /** Height of the flight volume, metres (≥ 40). */
  double height_m = 60.0;
  /** Length of the mission from start to goal across the middle of the area, metres (> 0). */
  double mission_m = 250.0;
  /** The stream: the same seed gives the same map everywhere (SplitMix64, no std:: draws). */
  uint64_t seed = 1;
};

/**
 * A fixed scenario in the DESIGN §2 schema, as YAML text: bounds [0, L]² × [0, height], the
 * mission (start and goal mission_m apart through the centre at a seeded heading, 8 → 14 m up),
 * static obstacles uniform over the area (boxes of 2–14 m footprint and 4–40 m height turned
 * about z, upright or slightly tilted cylinders of radius 1–5 m and height 5–40 m standing on the
 * ground, spheres of radius 1–6 m at 3–35 m), moving spheres of radius 0.5–2 m with peak speeds
 * 0.4–1.5 m/s and motions 3–15 m across, at 3–35 m; every obstacle keeps ≥ 6 m from start and
 * goal wherever it is, so the mission's ends are free (redrawn until it does). `episode:` makes
 * every moving obstacle active with random phases.
 * @throws ConfigError when a field of spec is out of its range.
 */
std::string RandomMapYaml(const RandomMapSpec& spec);

/** RandomMapYaml parsed (Scenario::FromYaml, source "random_map_<seed>.yaml"). */
std::shared_ptr<const Scenario> RandomMapScenario(const RandomMapSpec& spec);

}  // namespace uavnav::geometry

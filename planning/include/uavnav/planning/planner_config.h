#pragma once
/**
 * @file
 * Settings of the OMPL reference planner.
 */

#include <cstdint>
#include <string>

#include "uavnav/core/enum_names.h"

namespace uavnav::planning {

/** The OMPL planners ReferencePlanner can run. */
enum class PlannerType {
  kRrtStar,          ///< "rrtstar": ompl::geometric::RRTstar
  kInformedRrtStar,  ///< "informed_rrtstar": ompl::geometric::InformedRRTstar
  kPrmStar,          ///< "prmstar": ompl::geometric::PRMstar
  kBitStar,          ///< "bitstar": ompl::geometric::BITstar
};

/** The planner names of files and flags: "rrtstar", "informed_rrtstar", "prmstar", "bitstar". */
const core::EnumNames<PlannerType>& PlannerTypeNames();

/** "rrtstar", "informed_rrtstar", "prmstar" or "bitstar". */
std::string ToString(PlannerType type);

/**
 * Parses a planner name (the strings of ToString).
 * @throws geometry::ConfigError naming `source`, `key` and the bad value.
 */
PlannerType ParsePlannerType(const std::string& name, const std::string& source = "PlannerConfig",
                             const std::string& key = "planner");

/**
 * How ReferencePlanner plans. A plain aggregate; call Validate() after filling it in (the
 * ReferencePlanner constructor does).
 *
 * Determinism: every random generator the planner owns (state sampler, RRT*'s and PRM*'s goal
 * and roadmap draws, the path simplifier) is seeded from `seed` for each Plan() call, so RRT* and
 * PRM* repeat exactly when the run ends on an iteration count (`max_iterations` or
 * `iterations_after_first_solution`) rather than on the clock. A run that ends on
 * `time_limit_s` repeats its random draws but not its iteration count, hence not its path.
 * InformedRRT*'s ellipsoid sampler and BIT* keep private OMPL generators seeded from OMPL's
 * process-global seed (see SeedOmplGlobalRng), so they repeat only across whole processes.
 */
struct PlannerConfig {
  /** Which OMPL planner to run. */
  PlannerType planner = PlannerType::kRrtStar;
  /** Wall-clock budget of the planner's solve(), seconds (> 0). */
  double time_limit_s = 1.0;
  /** Stop after this many planner iterations; 0 = no limit. Makes runs repeatable. */
  int64_t max_iterations = 0;
  /**
   * Stop this many iterations after the first exact solution (RRT* variants; others ignore it);
   * -1 = keep improving until a limit. Used for fast replanning.
   */
  int64_t iterations_after_first_solution = -1;
  /** RRT* / InformedRRT* steering range, metres; 0 = OMPL's default (0.2 × space extent). */
  double range_m = 0.0;
  /** RRT* / InformedRRT* probability of sampling the goal, in [0, 1]. */
  double goal_bias = 0.05;
  /**
   * A state is valid when the clearance of the UAV sphere (radius uav_radius_m, surface to
   * surface, DESIGN §2) to every obstacle the plan considers is at least this, metres.
   */
  double safety_distance_m = 2.0;
  /** Radius of the UAV sphere used in the clearance, metres (0 = point query). */
  double uav_radius_m = 0.3;
  /**
   * Distance between validity checks along a motion, metres, in (0, 0.1]. Passed to OMPL as
   * setStateValidityCheckingResolution(resolution / space extent).
   */
  double validity_resolution_m = 0.1;
  /** Seed of the planner's own random generators (see the determinism note above). */
  uint32_t seed = 1;
  /** Shorten the path with OMPL's PathSimplifier (vertex reduction and shortcutting). */
  bool simplify = true;
  /**
   * Forbid descending motions (z may not decrease along the path) and sample z only between
   * the start's and the goal's altitude. The UAV cannot descend under the policy's action
   * limits (DESIGN §3), so a path it can fly must climb monotonically; the tracker sets this.
   */
  bool monotone_altitude = false;
  /**
   * Also avoid the scenario's dynamic obstacles, as static spheres (bounding radius +
   * dynamic_margin_m) at their positions at time dynamic_time_s with the file's phases.
   */
  bool include_dynamic_obstacles = false;
  /** Time at which dynamic obstacles are frozen when include_dynamic_obstacles, seconds. */
  double dynamic_time_s = 0.0;
  /** Inflation added to a dynamic obstacle's bounding radius, metres (>= 0). */
  double dynamic_margin_m = 0.5;

  /**
   * Checks every field.
   * @throws geometry::ConfigError("PlannerConfig", field, "must be ..., got ...").
   */
  void Validate() const;
};

}  // namespace uavnav::planning

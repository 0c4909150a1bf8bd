#pragma once
/**
 * @file
 * The RRT* reference path of a scenario, against which evaluation measures flown paths.
 */

#include <memory>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::experiments {

/**
 * The repeatable RRT* reference path around the static obstacles (an iteration budget, not the
 * clock; climbing only where `env` cannot descend, like the UAV), whose length ReferencePathLength
 * reports.
 */
planning::PlanResult PlanReferencePath(std::shared_ptr<const geometry::Scenario> scenario,
                                       const hybrid::EnvConfig& env);

/**
 * The RRT* reference path's waypoints (start first; empty if unsolved), remembered per scene
 * and envelope (the last 4096 of them) so that methods flying the same layouts plan it once.
 * Thread-safe.
 */
planning::Path ReferenceWaypoints(std::shared_ptr<const geometry::Scenario> scenario,
                                  const hybrid::EnvConfig& env);

/**
 * A repeatable RRT* reference path length around the static obstacles (0 if unsolved),
 * remembered per scene and envelope as ReferenceWaypoints. Thread-safe.
 */
double ReferencePathLength(std::shared_ptr<const geometry::Scenario> scenario,
                           const hybrid::EnvConfig& env);

}  // namespace uavnav::experiments

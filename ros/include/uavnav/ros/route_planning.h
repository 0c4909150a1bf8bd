#pragma once
/**
 * @file
 * The reference route the navigation node shows on `reference_path`.
 */

#include <Eigen/Core>
#include <memory>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::ros {

/**
 * An RRT* route from `start` to `goal` around the map's static obstacles at the env's safety
 * distance and UAV radius, in its vertical envelope (climbing only when the env cannot descend),
 * within an iteration budget of 4000 and time_limit_s (the settings of the evaluation's
 * reference paths, experiments/reference_path.h). Thread-safe (the scenario is immutable).
 */
planning::PlanResult PlanRoute(std::shared_ptr<const geometry::Scenario> map,
                               const hybrid::EnvConfig& env, const Eigen::Vector3d& start,
                               const Eigen::Vector3d& goal, double time_limit_s = 2.0);

}  // namespace uavnav::ros

#pragma once
/**
 * @file
 * A readable summary of a scenario: per-obstacle motion figures over one period.
 */

#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {

/** Figures of one obstacle, sampled over one period of its trajectory (once if static). */
struct ObstacleSummary {
  /** The obstacle's name. */
  std::string name;
  /** True for an entry of `dynamic_obstacles`. */
  bool dynamic = false;
  std::string shape;       ///< sphere, box, cylinder
  std::string trajectory;  ///< static, circular, ...
  /** Radius of the smallest sphere about the centre that contains the shape, metres. */
  double bounding_radius_m = 0.0;
  /** Period of the trajectory, seconds; 0 for a static one. */
  double period_s = 0.0;
  /** Largest speed of the centre over the samples, m/s. */
  double max_speed_mps = 0.0;
  /** Closest approach of the centre to the straight start-goal segment, metres. */
  double min_distance_to_line_m = 0.0;
  /** Smallest distance from the start / goal point to the obstacle surface, metres. */
  double min_start_clearance_m = 0.0;
  /** The same from the goal point, metres. */
  double min_goal_clearance_m = 0.0;
};

/** The summary `uavnav scene` prints. */
struct SceneSummary {
  /** The scenario's name. */
  std::string name;
  /** Length of the straight start-goal segment, metres. */
  double straight_line_length_m = 0.0;
  std::vector<ObstacleSummary> obstacles;  ///< static first, file order
};

/** Samples every trajectory at `samples_per_period` points (dense enough for 1 cm at 1.5 m/s). */
SceneSummary Summarize(const Scenario& scenario, int samples_per_period = 4000);

/** Distance from p to the segment [a, b], metres. */
double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b);

}  // namespace uavnav::geometry

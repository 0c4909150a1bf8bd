#pragma once
/**
 * @file Internal: the constraints a generated layout must satisfy (LayoutConstraints), checked
 * on candidate obstacles: the cut test, endpoint clearance, moving obstacles near the segment.
 */

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry::internal {

/**
 * Smallest signed distance from the segment [a, b] to the obstacle at its t = 0 position,
 * sampled every 5 cm (an upper bound of the true minimum).
 */
double SegmentDistance(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/**
 * Over one period of a moving obstacle: closest centre approach to the segment, and the
 * guaranteed (sample minimum minus the largest drift between samples) start / goal clearance.
 */
struct MotionCheck {
  double line_distance_m = std::numeric_limits<double>::infinity();
  double start_clearance_m = std::numeric_limits<double>::infinity();
  double goal_clearance_m = std::numeric_limits<double>::infinity();
};

/** MotionCheck of `o` against the segment [a, b], `samples` points over its period. */
MotionCheck CheckMotion(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        int samples);

/**
 * Checks a candidate static set (and the file's moving obstacles) for the mission a → b:
 * endpoint clearance, the file's moving obstacles near the segment, the cut count.
 * @return empty when it passes, else the failed constraint's key (with *detail saying why).
 */
std::string CheckStatic(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const LayoutConstraints& limits, const std::vector<Obstacle>& statics,
                        const std::vector<Obstacle>& fixed_dynamic, std::string* detail);

}  // namespace uavnav::geometry::internal

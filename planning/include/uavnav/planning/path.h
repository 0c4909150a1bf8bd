#pragma once
/**
 * @file
 * Polyline path utilities: length, arc-length interpolation, projection.
 */

#include <Eigen/Core>
#include <vector>

namespace uavnav::planning {

/** A polyline path: waypoints in the world frame, metres. */
using Path = std::vector<Eigen::Vector3d>;

/** Sum of segment lengths, metres (0 for fewer than two waypoints). */
double PathLength(const Path& path);

/**
 * The point at arc length s (metres) along the path; s is clamped to [0, length].
 * Precondition: path is not empty.
 */
Eigen::Vector3d PathPointAt(const Path& path, double s);

/**
 * Arc length of the point of the path nearest to p, searching only arc lengths in
 * [s_min, s_max] (clamped to the path). Precondition: path is not empty.
 */
double ProjectOntoPath(const Path& path, const Eigen::Vector3d& p, double s_min, double s_max);

/**
 * Points along the path spaced at most `step_m` apart (every waypoint included), for clearance
 * checks. Precondition: step_m > 0.
 */
Path SamplePath(const Path& path, double step_m);

}  // namespace uavnav::planning

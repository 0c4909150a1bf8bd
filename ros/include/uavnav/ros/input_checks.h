#pragma once
/**
 * @file
 * Whether a message may be used, and what it says in the map frame. A refused message is an
 * expected outcome (STYLE tier 2): each check returns the reason as text ("" when the message
 * is fine), which the node logs; nothing is published from a refused message.
 */

#include <Eigen/Core>
#include <string>

#include "uavnav/geometry/shape.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/kinematics.h"
#include "uavnav/ros/messages.h"

namespace uavnav::ros {

/**
 * Why an odometry message is refused, or "": a NaN or Inf entry, a zero stamp, a pose frame
 * other than the map frame, a twist frame other than the base or map frame, or an orientation
 * that is not a unit quaternion (|q| off 1 by more than 1e-3).
 */
std::string OdometryProblem(const OdometryInput& odometry, const FrameNames& frames);

/**
 * The velocity of an accepted odometry message in the map frame: the twist turned by the
 * orientation when it is in the base frame, as it is when it is in the map frame.
 */
Eigen::Vector3d MapVelocity(const OdometryInput& odometry, const FrameNames& frames);

/**
 * Why a goal is refused, or "": a NaN or Inf entry, a frame other than the map frame, a
 * position outside the flight volume (bounds, floor at min_altitude), or one where the UAV
 * sphere would touch or overlap a static obstacle of the map.
 */
std::string GoalProblem(const GoalInput& goal, const FrameNames& frames, const geometry::World& map,
                        const hybrid::FlightVolume& volume);

/**
 * Why an obstacle snapshot is refused as a whole, or "": a marker with a NaN or Inf entry, a
 * frame other than the map frame, a zero stamp, a type other than SPHERE, CUBE or CYLINDER, an
 * action other than ADD (DELETEALL only as the first marker), a non-positive scale, a
 * non-unit orientation, or two markers with the same ns and id. Markers are named by index
 * ("markers[3]: ...").
 */
std::string SnapshotProblem(const ObstacleSnapshot& snapshot, const FrameNames& frames);

/**
 * The time a snapshot describes, seconds: the stamp of its opening DELETEALL marker, else the
 * newest marker stamp, else (an empty snapshot) its receipt time.
 */
double SnapshotStamp(const ObstacleSnapshot& snapshot);

/**
 * The shape of an obstacle marker (precondition: SnapshotProblem accepted it): a sphere of
 * radius max(scale)/2, a box of edges scale, a cylinder of radius max(x, y)/2 and height z
 * (a sphere or cylinder whose marker is not round is taken at its largest extent).
 */
geometry::Shape MarkerShape(const ObstacleMarker& marker);

}  // namespace uavnav::ros

#pragma once
/**
 * @file
 * ROS messages ↔ the plain structs of uavnav/ros/messages.h (the only place that knows both).
 */

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

#include "uavnav/geometry/scenario.h"
#include "uavnav/ros/messages.h"
#include "uavnav/ros/navigation_core.h"

namespace uavnav::ros {

/** The odometry message as the navigation node reads it. */
OdometryInput FromMessage(const nav_msgs::Odometry& message);
/** The obstacle snapshot of a MarkerArray received at receipt_s. */
ObstacleSnapshot FromMessage(const visualization_msgs::MarkerArray& message, double receipt_s);
/** The goal message. */
GoalInput FromMessage(const geometry_msgs::PoseStamped& message);

/** An odometry message of `odometry` stamped `stamp`. */
nav_msgs::Odometry ToMessage(const OdometryInput& odometry, const ::ros::Time& stamp);
/** The snapshot as a MarkerArray (markers stamped stamp_s − (snapshot stamp − theirs)). */
visualization_msgs::MarkerArray ToMessage(const ObstacleSnapshot& snapshot,
                                          const ::ros::Time& stamp);
/** A goal message. */
geometry_msgs::PoseStamped ToMessage(const GoalInput& goal, const ::ros::Time& stamp);

/** A point message of a vector. */
geometry_msgs::Point ToPoint(const Eigen::Vector3d& v);

/** ROS time as seconds. */
inline double Seconds(const ::ros::Time& t) { return t.toSec(); }

/** The command's velocity as a TwistStamped in `frame`. */
geometry_msgs::TwistStamped CommandMessage(const NavigationCommand& command,
                                           const std::string& frame, const ::ros::Time& stamp);

/**
 * The `status` message of a command: one DiagnosticStatus "uavnav_node" whose message is the
 * mode (and the reason), with key-value pairs mode, reason, limits (policy | emergency),
 * velocity_command, clearance_m, goal_distance_m, trigger, maneuver, fallback, tracks,
 * proposed, mission, refused, last_refusal, decide_us, input_age_us (docs/ros.md).
 */
diagnostic_msgs::DiagnosticArray StatusMessage(const NavigationCommand& command,
                                               const ::ros::Time& stamp, int mission, long refused,
                                               const std::string& last_refusal, double decide_us,
                                               double input_age_us);

/** The value of `key` in the first status of a status message, or "" when absent. */
std::string StatusValue(const diagnostic_msgs::DiagnosticArray& status, const std::string& key);

/** The static obstacles of a map as rviz markers (ns "map") stamped `stamp` in `frame`. */
void AppendStaticMarkers(const geometry::Scenario& map, const std::string& frame,
                         const ::ros::Time& stamp, visualization_msgs::MarkerArray* out);

}  // namespace uavnav::ros

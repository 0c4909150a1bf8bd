#pragma once
/**
 * @file
 * What the ROS nodes read from and write into their messages, as plain structs (no ROS
 * headers): the nodes copy each message into one of these and hand it to the ROS-free logic
 * (input_checks.h, track_table.h, navigation_core.h), which unit tests reach without a master.
 * The message definitions and conventions are in docs/ros.md.
 */

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace uavnav::ros {

/** The frames the nodes know: everything they read or write is in one of them. */
struct FrameNames {
  /** The world frame (ENU, metres): poses, goals, obstacles and commands. */
  std::string map = "map";
  /** The vehicle's body frame (nav_msgs/Odometry's child_frame_id, MAVROS: base_link). */
  std::string base = "base_link";
};

/** nav_msgs/Odometry as the navigation node reads it. */
struct OdometryInput {
  /** header.stamp, seconds. */
  double stamp_s = 0.0;
  /** header.frame_id: the frame of the pose (must be the map frame). */
  std::string frame_id;
  /**
   * child_frame_id: the frame of the twist (ROS convention): the base frame (the twist is then
   * turned into the map frame by the pose's orientation) or the map frame itself.
   */
  std::string child_frame_id;
  /** pose.pose.position, metres. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** pose.pose.orientation (w, x, y, z as given), base to map. */
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /** twist.twist.linear in child_frame_id, m/s. */
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();
};

/** visualization_msgs/Marker type and action codes the obstacle messages use. */
inline constexpr int kMarkerCube = 1;
/** SPHERE. */
inline constexpr int kMarkerSphere = 2;
/** CYLINDER. */
inline constexpr int kMarkerCylinder = 3;
/** ADD (also MODIFY). */
inline constexpr int kMarkerAdd = 0;
/** DELETE. */
inline constexpr int kMarkerDelete = 2;
/** DELETEALL. */
inline constexpr int kMarkerDeleteAll = 3;

/**
 * One visualization_msgs/Marker of the `obstacles` topic: a tracked obstacle (SPHERE, CUBE or
 * CYLINDER with action ADD), or the DELETEALL marker that opens a snapshot.
 */
struct ObstacleMarker {
  /** header.stamp: when the obstacle was measured, seconds. */
  double stamp_s = 0.0;
  /** header.frame_id (must be the map frame). */
  std::string frame_id;
  /** ns and id: the track's identity across messages. */
  std::string ns;
  /** Marker id. */
  int id = 0;
  /** Marker type (kMarkerSphere, kMarkerCube, kMarkerCylinder). */
  int type = kMarkerSphere;
  /** Marker action (kMarkerAdd; kMarkerDeleteAll opens a snapshot). */
  int action = kMarkerAdd;
  /** pose.position: the shape's centre, metres. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** pose.orientation (w, x, y, z as given): the shape's fixed orientation. */
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /**
   * scale: full extents, metres: a sphere's diameter (x = y = z), a cube's edges, a cylinder's
   * diameter (x = y) and height (z; axis along the local z).
   */
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  /** True when the marker carries points[0]. */
  bool has_velocity = false;
  /** points[0]: the centre's velocity in the marker's frame, m/s (zero when absent). */
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  /** text: the obstacle's name in the map's scenario when it is one of its moving ones. */
  std::string name;
};

/**
 * One visualization_msgs/MarkerArray of the `obstacles` topic: a snapshot of every tracked
 * moving obstacle (an obstacle absent from it is no longer tracked).
 */
struct ObstacleSnapshot {
  /** The markers in message order. */
  std::vector<ObstacleMarker> markers;
  /** When the node received it, seconds (the snapshot's time when no marker stamps it). */
  double receipt_s = 0.0;
};

/** geometry_msgs/PoseStamped of the `goal` topic (only the position is used). */
struct GoalInput {
  /** header.stamp, seconds (0 is accepted: rviz stamps its goals, other tools may not). */
  double stamp_s = 0.0;
  /** header.frame_id (must be the map frame). */
  std::string frame_id;
  /** pose.position, metres. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** pose.orientation (checked for NaN/Inf only). */
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

}  // namespace uavnav::ros

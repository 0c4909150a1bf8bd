#pragma once
/**
 * @file
 * A flight as a rosbag holds it (odometry, obstacle snapshots, the node's status, the goal),
 * turned into a recording that `uavnav view` opens (DESIGN §10). The bag reading itself is the
 * ROS tool uavnav_bag_to_recording; this part needs no ROS.
 */

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uavnav/experiments/recording.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/episode_info.h"
#include "uavnav/hybrid/safety_supervisor.h"
#include "uavnav/ros/messages.h"

namespace uavnav::ros {

/** What the node's status said about one decision. */
struct StatusSample {
  /** The stamp of the odometry decided on, seconds. */
  double stamp_s = 0.0;
  /** The supervisor's trigger (kNone: the controller flew). */
  hybrid::Trigger trigger = hybrid::Trigger::kNone;
  /** Its maneuver (meaningful when trigger != kNone). */
  hybrid::Maneuver maneuver = hybrid::Maneuver::kTilt;
  /** Whether the node flew (mode policy or emergency_maneuver), not held or waited. */
  bool flying = true;
};

/** The messages of one flight, each list in bag order. */
struct FlightLog {
  /** The odometry messages: one recording step each. */
  std::vector<OdometryInput> odometry;
  /** The obstacle snapshots. */
  std::vector<ObstacleSnapshot> obstacles;
  /** The navigation node's status per decision. */
  std::vector<StatusSample> status;
  /** The goal flown to (the last goal message), if the bag has one. */
  std::optional<Eigen::Vector3d> goal;
  /** The simulator's outcome ("success", "collision", "timeout"), if the bag has it. */
  std::optional<hybrid::Outcome> outcome;
};

/**
 * The flight as a one-episode recording of `map` (the scenario the node flew; its start and goal
 * replaced by the first recorded position and the log's goal): one step per odometry message
 * from the first one the node flew on (its first flying status; all of them without status),
 * time from there, the tracks of the latest snapshot at or before it moved on to its
 * stamp, the clearance believed from them and the map, the status's trigger and maneuver of
 * that stamp. Moving obstacles are the map's named ones and one per other tracked shape (as
 * TrackTable assigns them), each drawn where it was last seen (before it was first seen: there).
 * Without an outcome in the log: collision if a believed clearance ≤ 0, success if the last
 * position is within the success radius of the goal, else timeout.
 * @throws core::ConfigError when the log has no odometry or a message SnapshotProblem /
 *   OdometryProblem refuses (naming it: "odometry[12]: ...").
 */
experiments::Recording FlightLogToRecording(const FlightLog& log,
                                            std::shared_ptr<const geometry::Scenario> map,
                                            const hybrid::EnvConfig& env, const FrameNames& frames,
                                            const std::string& method, uint64_t seed);

}  // namespace uavnav::ros

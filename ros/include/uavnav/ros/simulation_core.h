#pragma once
/**
 * @file
 * Everything uavnav_sim_node simulates, without ROS: the project's world and vehicle
 * (UavNavEnv) stepped one physics step per velocity command, and what it publishes of them.
 */

#include <Eigen/Core>
#include <cstdint>
#include <memory>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/ros/messages.h"

namespace uavnav::ros {

/**
 * The env a simulator node steps: `env` with one physics step per env step (action_repeat 1)
 * and the same time budget (max_steps · action_repeat physics steps). Kinematics, clearance,
 * collision, success and the disturbances run per physics step as in UavNavEnv; only the
 * per-decision parts differ (the rewards, and under disturbances the track loss, which is drawn
 * per env step: here every physics step).
 */
hybrid::EnvConfig PhysicsStepConfig(hybrid::EnvConfig env);

/**
 * A UavNavEnv on `scenario` flown by velocity commands from outside, one physics step each, with
 * the odometry, obstacle snapshot and goal messages of what its UAV perceives (the truth, or with
 * sensing disturbances the estimate). Not thread-safe.
 */
class SimulationCore {
 public:
  /**
   * @param scenario a fixed scenario or a generator (each Reset flies its seed's layout).
   * @param env the navigation's env settings (PhysicsStepConfig is applied here).
   * @throws core::ConfigError as UavNavEnv's constructor.
   */
  SimulationCore(std::shared_ptr<const geometry::Scenario> scenario, const hybrid::EnvConfig& env);

  /** Starts episode `seed` (UavNavEnv::Reset). @throws as UavNavEnv::Reset. */
  void Reset(uint64_t seed);
  /**
   * One physics step flying `velocity_mps` (map frame) at the policy's limits, or at the
   * emergency limits (the supervisor's maneuvers, "thrust reinforcement").
   * @throws std::invalid_argument for a non-finite command; std::logic_error when not running().
   */
  void Step(const Eigen::Vector3d& velocity_mps, bool emergency_limits);

  /** True after Reset and before the episode ended. */
  bool running() const { return env_.running(); }
  /** The episode so far (outcome, steps = physics steps, time, clearance). */
  const hybrid::EpisodeInfo& info() const { return env_.episode_info(); }
  /** Simulated time since Reset, seconds. */
  double time_s() const { return env_.time(); }
  /** The env. */
  const hybrid::UavNavEnv& env() const { return env_; }

  /**
   * The perceived own state as nav_msgs/Odometry: pose in the map frame (orientation identity:
   * the point-mass model has no attitude), twist in the base frame (= the map frame's axes).
   */
  OdometryInput Odometry(const FrameNames& frames, double stamp_s) const;
  /**
   * The perceived moving obstacles as a snapshot: a DELETEALL marker stamped stamp_s, then one
   * marker per track (ns "uavnav_sim", id its obstacle index, text its name, its shape, rotation,
   * centre and, in points[0], velocity; stamped stamp_s less the track's age).
   */
  ObstacleSnapshot Obstacles(const FrameNames& frames, double stamp_s) const;
  /** The episode's goal as a goal message. */
  GoalInput Goal(const FrameNames& frames, double stamp_s) const;

 private:
  hybrid::UavNavEnv env_;
};

}  // namespace uavnav::ros

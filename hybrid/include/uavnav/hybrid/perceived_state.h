#pragma once
/**
 * @file
 * What a UAV knows (DESIGN §13): the perceived state that the observation builder, every
 * controller and the safety supervisor decide on, and the fixed facts of a flight.
 *
 * Nothing here belongs to the simulator: UavNavEnv fills a PerceivedState from its truth (or,
 * with sensing disturbances, from its estimate), the ROS node fills one from odometry and
 * obstacle tracks, and both hand it to the same FlightStack.
 */

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/tracked_obstacle.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/kinematics.h"

namespace uavnav::hybrid {

/** Obstacles the observation lists, nearest first. */
inline constexpr int kObservedObstacles = 3;
/** Rays of the ray-reading observations (ObservationBuilder::RayDirections). */
inline constexpr int kRayCount = 34;

/**
 * The fixed facts of one flight (a mission in an area): the settings, where the UAV may be,
 * and its command envelopes. Built once per mission.
 */
struct FlightContext {
  /** The env settings (observation type, dt, safety distance, speeds, ...). */
  EnvConfig config;
  /** Where the UAV centre may be (bounds, floor at min_altitude). */
  FlightVolume volume;
  /** The policy's command limits (KinematicLimits::Policy). */
  KinematicLimits policy_limits;
  /** The emergency maneuvers' command limits (KinematicLimits::Emergency). */
  KinematicLimits emergency_limits;
  /** Origin of the absolute-position observation entries (paper15, extended27, rays), metres. */
  Eigen::Vector3d observation_origin = Eigen::Vector3d::Zero();
  /** The area size those entries are scaled by (position / size, goal vector / largest edge). */
  Eigen::Vector3d observation_size = Eigen::Vector3d::Ones();

  /**
   * The context of flying `area` (its bounds and min_altitude) with `config`; the observation
   * is scaled by the area's bounds.
   * @throws geometry::ConfigError when config is invalid.
   */
  static FlightContext For(const EnvConfig& config, const geometry::Scenario& area);
};

/**
 * The observation's horizontal frame: a heading about z (the goal direction for `egocentric`,
 * else 0). Actions are read in it; it turns vectors between it and the world.
 */
class ActionFrame {
 public:
  /** The world frame (yaw 0). */
  ActionFrame() = default;
  /** A frame turned by yaw_rad from +x toward +y. */
  explicit ActionFrame(double yaw_rad);
  /** The heading, radians. */
  double yaw() const { return yaw_; }
  /** A frame vector in world coordinates. */
  Eigen::Vector3d ToWorld(const Eigen::Vector3d& v) const {
    return {cos_ * v.x() - sin_ * v.y(), sin_ * v.x() + cos_ * v.y(), v.z()};
  }
  /** A world vector in frame coordinates. */
  Eigen::Vector3d FromWorld(const Eigen::Vector3d& v) const {
    return {cos_ * v.x() + sin_ * v.y(), -sin_ * v.x() + cos_ * v.y(), v.z()};
  }
  /** The world-frame velocity command of an action (ActionToVelocity, turned into the world). */
  Eigen::Vector3d ActionToVelocityCommand(const EnvConfig& config,
                                          const Eigen::Vector3f& action) const {
    return ToWorld(ActionToVelocity(config, action));
  }
  /** The action of a world-frame velocity command (clamped to the policy's box). */
  Eigen::Vector3f VelocityCommandToAction(const EnvConfig& config,
                                          const Eigen::Vector3d& velocity) const {
    return VelocityToAction(config, FromWorld(velocity));
  }

 private:
  double yaw_ = 0.0;
  double cos_ = 1.0;
  double sin_ = 0.0;
};

/** One obstacle as the UAV perceives it, with its clearance from the perceived position. */
struct PerceivedObstacle {
  /** Index into the map's Scenario::obstacles(). */
  int obstacle = -1;
  /** Clearance from the perceived UAV position to the obstacle at its perceived centre, m. */
  double distance_m = 0.0;
  /** The obstacle's nearest surface point from there, world frame. */
  Eigen::Vector3d nearest_point = Eigen::Vector3d::Zero();
  /** Its perceived centre, metres. */
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /** Its perceived centre velocity, m/s. */
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/**
 * What the sensors are known not to tell exactly, told to the supervisor's estimate view
 * (SupervisorView::kEstimate): 1-σ noise levels, the latency and the velocity loop's lag.
 * All zero for a perfect sensor.
 */
struct SensingUncertainty {
  /** How old the own-state estimate is, seconds (its latency). */
  double latency_s = 0.0;
  /** Own position noise, 1 σ per axis, metres. */
  double position_noise_m = 0.0;
  /** Own velocity noise, 1 σ per axis, m/s. */
  double velocity_noise_mps = 0.0;
  /** Tracked obstacles' centre noise, 1 σ per axis, metres. */
  double obstacle_position_noise_m = 0.0;
  /** Tracked obstacles' velocity noise, 1 σ per axis, m/s. */
  double obstacle_velocity_noise_mps = 0.0;
  /** Time constant of the vehicle's velocity response, seconds (0: the ideal step). */
  double response_time_s = 0.0;
};

/**
 * What the UAV knows at one instant: its own state estimate, the static map, the tracked moving
 * obstacles, the goal and the time. The observation, the controllers and the supervisor read
 * nothing else.
 *
 * Derived lists (`closest`, `nearest`) are filled by whoever builds the state — the simulator
 * computes them exactly in its clearance pass, FillNearest computes them from the map and the
 * tracks — so that the consumers do not compute them again.
 */
struct PerceivedState {
  /** Time since the mission started, seconds. */
  double time_s = 0.0;
  /** True when this is an estimate (noise, latency, lost tracks), false for the truth. */
  bool estimated = false;
  /** Own position estimate, world frame, metres. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Own velocity over ground estimate, m/s. */
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  /** The goal, metres. */
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  /**
   * The map: every obstacle's shape, and the static obstacles' poses (its active obstacles
   * that do not move). Moving obstacles' positions are never read from it — only `tracks`
   * (except by the supervisor's analysis-only oracle prediction). Not owned; must outlive use.
   */
  const geometry::World* map = nullptr;
  /** The moving obstacles as tracked now (lost tracks are absent), in the map's active() order. */
  std::vector<geometry::TrackedObstacle> tracks;
  /**
   * How far `tracks` reach, metres: every moving obstacle the sensors know of that can come
   * within this clearance of `position` is in `tracks` (+inf: every one they know of). The
   * simulator's truth view fills only the range its readers need (Controller::track_range_m,
   * SafetySupervisor::TrackRange), so that a decision does not evaluate every moving obstacle
   * of a large map; the estimate and the ROS node fill every track (+inf).
   */
  double tracks_range_m = std::numeric_limits<double>::infinity();
  /**
   * The known obstacles (static and tracked) of smallest clearance from `position`,
   * ascending, first num_closest valid; the supervisor's trigger reads them.
   */
  std::array<PerceivedObstacle, kObservedObstacles> closest{};
  /** Valid entries of closest. */
  int num_closest = 0;
  /** The smallest clearance to a known obstacle (+inf if none), metres. */
  double min_clearance_m = std::numeric_limits<double>::infinity();
  /**
   * The observation's obstacles (for the ray-reading observations the nearest MOVING ones;
   * else the nearest of all), ascending clearance, first num_nearest valid.
   */
  std::array<PerceivedObstacle, kObservedObstacles> nearest{};
  /** Valid entries of nearest. */
  int num_nearest = 0;
  /** Where the range sensor was when it measured (the rays' origin), metres. */
  Eigen::Vector3d ray_origin = Eigen::Vector3d::Zero();
  /** Noise on each ray's range, metres (zero for a perfect sensor). */
  std::array<double, kRayCount> ray_noise_m{};
  /** What the sensors cannot tell (all zero for the truth). */
  SensingUncertainty uncertainty;
};

/**
 * Fills state->closest / num_closest / min_clearance_m and state->nearest / num_nearest
 * (moving only when `moving_only`) from the map's static obstacles and the tracks, exactly
 * (ties: static obstacles first in active() order, then tracks in their order). For callers
 * that build a PerceivedState from messages (the ROS node); the simulator fills the lists in
 * its own clearance pass. Precondition: state->map is set.
 */
void FillNearest(PerceivedState* state, bool moving_only);

}  // namespace uavnav::hybrid

#pragma once
/**
 * @file
 * The UAV's point-mass kinematics (DESIGN §3) as pure functions, shared by the env and
 * the safety supervisor's maneuver prediction.
 */

#include <Eigen/Core>

#include "uavnav/hybrid/env_config.h"
#include "uavnav/planning/velocity_limits.h"

namespace uavnav::hybrid {

/** Kinematic state of the UAV centre. */
struct UavState {
  /** Position, world frame, metres. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Velocity, world frame, m/s. */
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/**
 * Limits of a velocity command: the command is clamped into the velocity envelope per axis
 * (|vx|, |vy| <= max_horizontal_speed_mps, vz in [min, max]_vertical_speed_mps), and each velocity
 * component changes by at most max_accel_mps2 · dt per step.
 */
struct KinematicLimits {
  /** The velocity envelope, m/s (planning's VelocityLimits: one vocabulary for both). */
  planning::VelocityLimits velocity;
  /** Per-axis acceleration limit, m/s² (> 0). */
  double max_accel_mps2 = 0.0;

  /** The policy's limits: max_horizontal_speed, [min, max]_vertical_speed and max_accel. */
  static KinematicLimits Policy(const EnvConfig& config);
  /**
   * The emergency maneuvers' limits ("thrust reinforcement"): ±emergency_speed on every axis,
   * emergency_accel. EnvConfig is their one owner; the safety supervisor flies them.
   */
  static KinematicLimits Emergency(const EnvConfig& config);

  /** Finite, max_horizontal_speed > 0, min_vertical_speed <= 0 < max_vertical_speed, accel > 0. */
  bool valid() const;
};

/**
 * Where the UAV centre may be: the scenario bounds, with the floor raised to min_altitude.
 */
struct FlightVolume {
  /** Lower corner, metres (z = max(bounds_min.z, min_altitude)). */
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  /** Upper corner, metres. */
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/**
 * One kinematic step (DESIGN §3), per axis i, with the envelope as a box [lo, hi] =
 * [−h, h] × [−h, h] × [min_vertical, max_vertical] (h = max_horizontal_speed):
 *   c_i  = clamp(v_cmd_i, lo_i, hi_i)
 *   v'_i = v_i + clamp(c_i − v_i, −max_accel·dt, +max_accel·dt)
 *   p'_i = p_i + v'_i·dt, then clamped to [volume.min_i, volume.max_i]; when clamped, the
 *          outward component of v' is set to 0 (the inward one is kept).
 * Pure and deterministic; the caller guarantees finite inputs, valid limits and dt > 0.
 */
UavState PredictKinematics(const UavState& state, const Eigen::Vector3d& velocity_command,
                           const KinematicLimits& limits, const FlightVolume& volume, double dt);

/** How a real vehicle departs from the ideal velocity loop (DESIGN §12); the ideal by default. */
struct VehicleResponse {
  /** τ of a first-order velocity response, seconds (0: the acceleration-limited step). */
  double time_constant_s = 0.0;
  /** Per-axis factor on the (clamped) command: the loop's gain error. */
  Eigen::Vector3d gain = Eigen::Vector3d::Ones();
  /** Wind, m/s: added to the velocity the position moves with (the loop does not reject it). */
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
};

/**
 * PredictKinematics with a vehicle response, per axis i:
 *   c_i  = g_i · clamp(v_cmd_i, lo_i, hi_i)
 *   v'_i = v_i + clamp((c_i − v_i)·(1 − exp(−dt/τ)), ±max_accel·dt)   (τ = 0: factor 1)
 *   p'_i = p_i + (v'_i + w_i)·dt, clamped to the volume as there (the outward v' set to 0).
 * With the default response it is PredictKinematics up to rounding (the env calls the ideal
 * one when no disturbance is on, so that envs without disturbances stay bit-identical).
 */
UavState PredictKinematics(const UavState& state, const Eigen::Vector3d& velocity_command,
                           const KinematicLimits& limits, const FlightVolume& volume, double dt,
                           const VehicleResponse& response);

/**
 * The paper's action mapping (§3.4): action a ∈ [-1, 1]³ (clipped first) to a velocity command
 * vx, vy = max_horizontal_speed·a_x,y; vz = min_vertical_speed + (max − min)·(a_z + 1)/2,
 * i.e. 1.5·a_x, 1.5·a_y, 0.75·(a_z + 1) m/s by default.
 */
Eigen::Vector3d ActionToVelocity(const EnvConfig& config, const Eigen::Vector3f& action);

/**
 * The inverse of ActionToVelocity on the policy's command box: the normalised action whose
 * command is `velocity` clamped to the policy limits (for baselines that think in velocities).
 */
Eigen::Vector3f VelocityToAction(const EnvConfig& config, const Eigen::Vector3d& velocity);

}  // namespace uavnav::hybrid

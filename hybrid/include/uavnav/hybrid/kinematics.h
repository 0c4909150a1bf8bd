#pragma once
/** @file The UAV's point-mass kinematics (DESIGN §3) as pure functions, shared by the env and
 *  the safety supervisor's maneuver prediction. */

#include <Eigen/Core>

#include "uavnav/hybrid/env_config.h"

namespace uavnav::hybrid {

/** Kinematic state of the UAV centre. */
struct UavState {
  /** Position, world frame, metres. */
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /** Velocity, world frame, m/s. */
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

/**
 * Limits of a velocity command: each component of the command is clamped to
 * [min_velocity_i, max_velocity_i], and each velocity component changes by at most
 * max_accel · dt per step.
 */
struct KinematicLimits {
  /** Per-axis lower command limit, m/s. */
  Eigen::Vector3d min_velocity = Eigen::Vector3d::Zero();
  /** Per-axis upper command limit, m/s. */
  Eigen::Vector3d max_velocity = Eigen::Vector3d::Zero();
  /** Per-axis acceleration limit, m/s² (> 0). */
  double max_accel = 0.0;

  /** The policy's limits: ±max_horizontal_speed in x, y; [min, max]_vertical_speed in z. */
  static KinematicLimits Policy(const EnvConfig& config);
  /** Emergency maneuvers' limits: ±emergency_speed on every axis, emergency_accel. */
  static KinematicLimits Emergency(const EnvConfig& config);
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
 * One kinematic step (DESIGN §3), per axis i:
 *   c_i  = clamp(v_cmd_i, min_velocity_i, max_velocity_i)
 *   v'_i = v_i + clamp(c_i − v_i, −max_accel·dt, +max_accel·dt)
 *   p'_i = p_i + v'_i·dt, then clamped to [volume.min_i, volume.max_i]; when clamped, the
 *          outward component of v' is set to 0 (the inward one is kept).
 * Pure and deterministic; the caller guarantees finite inputs and max_accel, dt > 0.
 */
UavState PredictKinematics(const UavState& state, const Eigen::Vector3d& velocity_command,
                           const KinematicLimits& limits, const FlightVolume& volume, double dt);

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

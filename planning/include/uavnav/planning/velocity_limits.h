#pragma once
/**
 * @file
 * The UAV's velocity command limits and the projection onto them.
 */

#include <Eigen/Core>
#include <string>

namespace uavnav::planning {

/**
 * The UAV's velocity envelope, m/s: |vx|, |vy| <= max_horizontal_speed_mps and
 * vz in [min_vertical_speed_mps, max_vertical_speed_mps]. The one vocabulary of velocity limits:
 * the planners' commands, the env's policy and emergency limits (hybrid::EnvConfig, whose YAML
 * keys are these names without the unit) and the kinematics use it. Defaults are the policy's
 * action limits (DESIGN §3): |vx|, |vy| <= 1.5 and vz in [0, 1.5] (the UAV cannot descend).
 */
struct VelocityLimits {
  /** Largest |vx| and |vy|, m/s (> 0). */
  double max_horizontal_speed_mps = 1.5;
  /** Lowest vz, m/s (<= 0; 0 = no descent, -0.75 = down at up to 0.75 m/s). */
  double min_vertical_speed_mps = 0.0;
  /** Largest vz (climb), m/s (> 0). */
  double max_vertical_speed_mps = 1.5;

  /** Whether Validate() would pass: all finite, horizontal > 0, min_vertical <= 0 < max_vertical. */
  bool valid() const;

  /**
   * @throws geometry::ConfigError(source, "<key_prefix>.<field>", ...) for a bad field.
   */
  void Validate(const std::string& source = "VelocityLimits",
                const std::string& key_prefix = "limits") const;

  /**
   * The command closest in direction to `v` that satisfies the limits: a forbidden vertical
   * component is dropped first, then the whole vector is scaled down uniformly until every
   * component fits (direction kept, speed reduced). NaN components become 0.
   */
  Eigen::Vector3d Apply(const Eigen::Vector3d& v) const;

  /**
   * The fastest command along `direction` (need not be unit) inside the limits, after dropping
   * a forbidden vertical component; zero for a zero or NaN direction.
   */
  Eigen::Vector3d FullSpeedAlong(const Eigen::Vector3d& direction) const;
};

}  // namespace uavnav::planning

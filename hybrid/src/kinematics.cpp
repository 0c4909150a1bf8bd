#include "uavnav/hybrid/kinematics.h"

#include <algorithm>

namespace uavnav::hybrid {

KinematicLimits KinematicLimits::Policy(const EnvConfig& config) {
  KinematicLimits limits;
  limits.min_velocity = Eigen::Vector3d(-config.max_horizontal_speed, -config.max_horizontal_speed,
                                        config.min_vertical_speed);
  limits.max_velocity = Eigen::Vector3d(config.max_horizontal_speed, config.max_horizontal_speed,
                                        config.max_vertical_speed);
  limits.max_accel = config.max_accel;
  return limits;
}

KinematicLimits KinematicLimits::Emergency(const EnvConfig& config) {
  KinematicLimits limits;
  limits.min_velocity = Eigen::Vector3d::Constant(-config.emergency_speed);
  limits.max_velocity = Eigen::Vector3d::Constant(config.emergency_speed);
  limits.max_accel = config.emergency_accel;
  return limits;
}

UavState PredictKinematics(const UavState& state, const Eigen::Vector3d& velocity_command,
                           const KinematicLimits& limits, const FlightVolume& volume, double dt) {
  UavState next;
  const double max_dv = limits.max_accel * dt;
  for (int i = 0; i < 3; ++i) {
    const double command =
        std::clamp(velocity_command[i], limits.min_velocity[i], limits.max_velocity[i]);
    double v = state.velocity[i] + std::clamp(command - state.velocity[i], -max_dv, max_dv);
    double p = state.position[i] + v * dt;
    // Clamp to the volume; the component pushing outward is stopped, the inward one kept.
    if (p < volume.min[i]) {
      p = volume.min[i];
      v = std::max(v, 0.0);
    } else if (p > volume.max[i]) {
      p = volume.max[i];
      v = std::min(v, 0.0);
    }
    next.position[i] = p;
    next.velocity[i] = v;
  }
  return next;
}

Eigen::Vector3d ActionToVelocity(const EnvConfig& config, const Eigen::Vector3f& action) {
  const Eigen::Vector3d a = action.cast<double>().cwiseMax(-1.0).cwiseMin(1.0);
  return Eigen::Vector3d(
      config.max_horizontal_speed * a.x(), config.max_horizontal_speed * a.y(),
      config.min_vertical_speed +
          0.5 * (config.max_vertical_speed - config.min_vertical_speed) * (a.z() + 1.0));
}

Eigen::Vector3f VelocityToAction(const EnvConfig& config, const Eigen::Vector3d& velocity) {
  const double h = config.max_horizontal_speed;
  const double span = config.max_vertical_speed - config.min_vertical_speed;
  Eigen::Vector3d a(velocity.x() / h, velocity.y() / h,
                    2.0 * (velocity.z() - config.min_vertical_speed) / span - 1.0);
  return a.cwiseMax(-1.0).cwiseMin(1.0).cast<float>();
}

}  // namespace uavnav::hybrid

#include "uavnav/hybrid/kinematics.h"

#include <algorithm>
#include <cmath>

namespace uavnav::hybrid {
namespace {

// Clamps axis i of p to the volume; the component of v pushing outward is stopped, the inward
// one kept.
void ClampToVolume(const FlightVolume& volume, int i, double* p, double* v) {
  if (*p < volume.min[i]) {
    *p = volume.min[i];
    *v = std::max(*v, 0.0);
  } else if (*p > volume.max[i]) {
    *p = volume.max[i];
    *v = std::min(*v, 0.0);
  }
}

}  // namespace

KinematicLimits KinematicLimits::Policy(const EnvConfig& config) {
  KinematicLimits limits;
  limits.velocity.max_horizontal_speed_mps = config.max_horizontal_speed_mps;
  limits.velocity.min_vertical_speed_mps = config.min_vertical_speed_mps;
  limits.velocity.max_vertical_speed_mps = config.max_vertical_speed_mps;
  limits.max_accel_mps2 = config.max_accel_mps2;
  return limits;
}

KinematicLimits KinematicLimits::Emergency(const EnvConfig& config) {
  KinematicLimits limits;
  limits.velocity.max_horizontal_speed_mps = config.emergency_speed_mps;
  limits.velocity.min_vertical_speed_mps = -config.emergency_speed_mps;
  limits.velocity.max_vertical_speed_mps = config.emergency_speed_mps;
  limits.max_accel_mps2 = config.emergency_accel_mps2;
  return limits;
}

bool KinematicLimits::valid() const {
  return velocity.valid() && std::isfinite(max_accel_mps2) && max_accel_mps2 > 0.0;
}

UavState PredictKinematics(const UavState& state, const Eigen::Vector3d& velocity_command,
                           const KinematicLimits& limits, const FlightVolume& volume, double dt) {
  UavState next;
  const double max_dv = limits.max_accel_mps2 * dt;
  const double h = limits.velocity.max_horizontal_speed_mps;
  const double lo[3] = {-h, -h, limits.velocity.min_vertical_speed_mps};
  const double hi[3] = {h, h, limits.velocity.max_vertical_speed_mps};
  for (int i = 0; i < 3; ++i) {
    const double command = std::clamp(velocity_command[i], lo[i], hi[i]);
    double v = state.velocity[i] + std::clamp(command - state.velocity[i], -max_dv, max_dv);
    double p = state.position[i] + v * dt;
    ClampToVolume(volume, i, &p, &v);
    next.position[i] = p;
    next.velocity[i] = v;
  }
  return next;
}

UavState PredictKinematics(const UavState& state, const Eigen::Vector3d& velocity_command,
                           const KinematicLimits& limits, const FlightVolume& volume, double dt,
                           const VehicleResponse& response) {
  UavState next;
  const double max_dv = limits.max_accel_mps2 * dt;
  const double h = limits.velocity.max_horizontal_speed_mps;
  const double lo[3] = {-h, -h, limits.velocity.min_vertical_speed_mps};
  const double hi[3] = {h, h, limits.velocity.max_vertical_speed_mps};
  // The fraction of the gap a first-order response closes in dt (1: the ideal step).
  const double closes = response.time_constant_s > 0.0 ? -std::expm1(-dt / response.time_constant_s) : 1.0;
  for (int i = 0; i < 3; ++i) {
    const double command = response.gain[i] * std::clamp(velocity_command[i], lo[i], hi[i]);
    double v = state.velocity[i] + std::clamp(closes * (command - state.velocity[i]), -max_dv, max_dv);
    double p = state.position[i] + (v + response.wind[i]) * dt;
    ClampToVolume(volume, i, &p, &v);
    next.position[i] = p;
    next.velocity[i] = v;
  }
  return next;
}

Eigen::Vector3d ActionToVelocity(const EnvConfig& config, const Eigen::Vector3f& action) {
  const Eigen::Vector3d a = action.cast<double>().cwiseMax(-1.0).cwiseMin(1.0);
  return Eigen::Vector3d(
      config.max_horizontal_speed_mps * a.x(), config.max_horizontal_speed_mps * a.y(),
      config.min_vertical_speed_mps +
          0.5 * (config.max_vertical_speed_mps - config.min_vertical_speed_mps) * (a.z() + 1.0));
}

Eigen::Vector3f VelocityToAction(const EnvConfig& config, const Eigen::Vector3d& velocity) {
  const double h = config.max_horizontal_speed_mps;
  const double span = config.max_vertical_speed_mps - config.min_vertical_speed_mps;
  Eigen::Vector3d a(velocity.x() / h, velocity.y() / h,
                    2.0 * (velocity.z() - config.min_vertical_speed_mps) / span - 1.0);
  return a.cwiseMax(-1.0).cwiseMin(1.0).cast<float>();
}

}  // namespace uavnav::hybrid

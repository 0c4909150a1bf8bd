#include "uavnav/hybrid/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uavnav/core/random.h"

namespace uavnav::hybrid {

policy::Action StraightController::Act(const UavNavEnv& env, const policy::Observation&) {
  const EnvConfig& c = env.config();
  // Toward the goal, without descending (the policy's vz is >= 0), scaled to the largest
  // multiple inside the command box.
  Eigen::Vector3d direction = env.goal() - env.position();
  direction.z() = std::max(direction.z(), 0.0);
  const Eigen::Vector3d limit(c.max_horizontal_speed, c.max_horizontal_speed, c.max_vertical_speed);
  double scale = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::abs(direction[i]) > 1e-12) scale = std::min(scale, limit[i] / std::abs(direction[i]));
  }
  const Eigen::Vector3d velocity =
      std::isfinite(scale) ? Eigen::Vector3d(scale * direction) : Eigen::Vector3d::Zero();
  return env.VelocityCommandToAction(velocity);
}

void RandomController::Reset(const UavNavEnv&, uint64_t seed) {
  rng_.seed(seed ^ 0x9e3779b97f4a7c15ULL);
}

policy::Action RandomController::Act(const UavNavEnv&, const policy::Observation&) {
  policy::Action a(3);
  for (int i = 0; i < 3; ++i) {
    a[i] = static_cast<float>(core::UniformUnit(rng_) * 2.0 - 1.0);
  }
  return a;
}

}  // namespace uavnav::hybrid

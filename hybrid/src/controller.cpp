#include "uavnav/hybrid/controller.h"

#include <algorithm>

#include "uavnav/core/random.h"

namespace uavnav::hybrid {

policy::Action StraightController::Act(const ControlInput& input) {
  // Toward the goal, without descending (the paper's policy cannot), at the largest multiple
  // inside the policy's velocity envelope.
  Eigen::Vector3d direction = input.state.goal - input.state.position;
  direction.z() = std::max(direction.z(), 0.0);
  const Eigen::Vector3d velocity = input.context.policy_limits.velocity.FullSpeedAlong(direction);
  return input.ToAction(velocity);
}

void RandomController::Reset(const PerceivedState&, const FlightContext&, uint64_t seed) {
  rng_.seed(seed ^ 0x9e3779b97f4a7c15ULL);
}

policy::Action RandomController::Act(const ControlInput&) {
  policy::Action a(3);
  for (int i = 0; i < 3; ++i) {
    a[i] = static_cast<float>(core::UniformUnit(rng_) * 2.0 - 1.0);
  }
  return a;
}

}  // namespace uavnav::hybrid

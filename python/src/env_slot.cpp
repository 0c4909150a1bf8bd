#include "env_slot.h"

#include <cstring>
#include <random>

namespace uavnav::python {

EnvSlot::EnvSlot(std::shared_ptr<const geometry::Scenario> scenario,
                 const hybrid::EnvConfig& config,
                 const std::optional<hybrid::SupervisorConfig>& supervisor, uint64_t stride)
    : env_(std::move(scenario), config), stride_(stride) {
  if (supervisor) stack_ = std::make_unique<hybrid::FlightStack>(nullptr, *supervisor);
}

uint64_t EnvSlot::Reset(std::optional<uint64_t> seed) {
  if (!seed) {
    if (!next_seed_) {
      // Gymnasium seeds an unseeded env from OS entropy; 63 bits keep it a valid Python int.
      std::random_device entropy;
      next_seed_ = ((static_cast<uint64_t>(entropy()) << 32) | entropy()) >> 1;
    }
    seed = *next_seed_;
  }
  env_.Reset(*seed);
  if (stack_) hybrid::ResetFlight(env_, *stack_, *seed);
  next_seed_ = *seed + stride_;
  was_reset_ = true;
  return *seed;
}

StepReport EnvSlot::Step(const float* action, float* observation) {
  std::memcpy(action_.data(), action, 3 * sizeof(float));
  StepReport report;
  policy::StepResult result;
  if (stack_) {
    hybrid::SupervisorDecision decision;
    result = hybrid::FlyAction(env_, *stack_, action_, &decision);
    report.supervised = decision.supervising();
    report.maneuver = decision.maneuver;
    report.trigger = decision.trigger;
  } else {
    result = env_.Step(action_);
  }
  report.reward = result.reward;
  report.terminated = result.terminated;
  report.truncated = result.truncated;
  std::memcpy(observation, result.observation.data(), sizeof(float) * result.observation.size());
  return report;
}

void EnvSlot::WriteObservation(float* observation) const {
  const policy::Observation obs = env_.CurrentObservation();
  std::memcpy(observation, obs.data(), sizeof(float) * obs.size());
}

}  // namespace uavnav::python

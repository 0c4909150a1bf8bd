#include "uavnav/hybrid/policy_controller.h"

#include <stdexcept>

#include "uavnav/hybrid/observation_builder.h"

namespace uavnav::hybrid {

PolicyController::PolicyController(const std::string& checkpoint_path, bool deterministic)
    : path_(checkpoint_path),
      deterministic_(deterministic),
      metadata_(),
      agent_(policy::LoadAgent(checkpoint_path, &metadata_)),
      action_(agent_->action_dim()) {}

void PolicyController::Reset(const PerceivedState&, const FlightContext& context, uint64_t seed) {
  const int dim = ObservationBuilder::Dim(context.config.observation);
  if (dim != agent_->observation_dim() || agent_->action_dim() != 3) {
    throw std::invalid_argument(path_ + ": the agent expects " +
                                std::to_string(agent_->observation_dim()) +
                                " observations, the environment gives " + std::to_string(dim) +
                                " (check the env config's observation type)");
  }
  rng_ = policy::Rng(policy::MixSeed(seed, 0xac7));
}

policy::Action PolicyController::Act(const ControlInput& input) {
  agent_->ActInto(input.observation, deterministic_, rng_, action_);
  return action_;
}

}  // namespace uavnav::hybrid

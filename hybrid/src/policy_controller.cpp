#include "uavnav/hybrid/policy_controller.h"

#include <stdexcept>

namespace uavnav::hybrid {

PolicyController::PolicyController(const std::string& checkpoint_path, bool deterministic)
    : path_(checkpoint_path),
      deterministic_(deterministic),
      metadata_(),
      agent_(policy::LoadAgent(checkpoint_path, &metadata_)),
      action_(agent_->action_dim()) {}

void PolicyController::Reset(const UavNavEnv& env, uint64_t seed) {
  if (env.observation_dim() != agent_->observation_dim() || env.action_dim() != agent_->action_dim()) {
    throw std::invalid_argument(path_ + ": the agent expects " +
                                std::to_string(agent_->observation_dim()) +
                                " observations, the environment gives " +
                                std::to_string(env.observation_dim()) +
                                " (check the env config's observation type)");
  }
  rng_ = policy::Rng(policy::MixSeed(seed, 0xac7));
}

policy::Action PolicyController::Act(const UavNavEnv&, const policy::Observation& observation) {
  agent_->ActInto(observation, deterministic_, rng_, action_);
  return action_;
}

}  // namespace uavnav::hybrid

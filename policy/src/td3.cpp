#include "uavnav/policy/td3.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "state_io.h"

namespace uavnav::policy {

DeterministicAgent::DeterministicAgent(const AgentConfig& config, int observation_dim,
                                       int action_dim, Rng& rng, int num_critics, bool smoothing,
                                       int policy_delay, const char* algorithm)
    : Agent(config, algorithm, observation_dim, action_dim),
      learner_(config, observation_dim, action_dim, num_critics, smoothing),
      policy_delay_(policy_delay) {
  learner_.Initialize(rng);
}

void DeterministicAgent::ActInto(const Eigen::Ref<const Observation>& observation,
                                 bool /*deterministic*/, Rng& /*rng*/, Eigen::Ref<Action> action) {
  CheckActSizes(observation, action, observation_dim_, action_dim_);
  learner_.Act(observation, action);
}

ActorNetwork DeterministicAgent::DeterministicActor() const {
  return ActorNetworkOf(learner_.actor, action_dim_);
}

UpdateInfo DeterministicAgent::UpdateOnBatch(const TransitionBatch<float>& batch, Rng& rng) {
  if (batch.size() != config_.batch_size) {
    throw std::invalid_argument("Agent::UpdateOnBatch: batch of " + std::to_string(batch.size()) +
                                ", config.batch_size is " + std::to_string(config_.batch_size));
  }
  // TD3 (Fujimoto's reference code): the actor and targets move when the count is a multiple.
  const bool with_actor = (update_steps_ + 1) % policy_delay_ == 0;
  learner_.DrawNoise(rng);
  const Td3Losses losses = learner_.ComputeGradients(batch, with_actor);
  if (!std::isfinite(losses.critic)) ThrowDiverged("critic loss", losses.critic);
  if (!std::isfinite(losses.actor)) ThrowDiverged("actor loss", losses.actor);
  learner_.ApplyGradients(learning_rate_scale_, with_actor);
  ++update_steps_;
  UpdateInfo info;
  info.critic_loss = losses.critic;
  info.actor_loss = losses.actor;
  info.actor_updated = with_actor;
  return info;
}

bool DeterministicAgent::ParametersFinite() const {
  const auto& l = learner_;
  bool ok = l.actor.parameters().allFinite() && l.actor_target.parameters().allFinite();
  for (size_t j = 0; j < l.critic.size(); ++j) {
    ok = ok && l.critic[j].parameters().allFinite() && l.target[j].parameters().allFinite();
  }
  return ok;
}

void DeterministicAgent::WriteState(BinaryWriter* out) const {
  const auto& l = learner_;
  WriteNetwork(l.actor, "actor", out);
  WriteNetwork(l.actor_target, "target_actor", out);
  for (size_t j = 0; j < l.critic.size(); ++j) {
    WriteNetwork(l.critic[j], "critic" + std::to_string(j + 1), out);
    WriteNetwork(l.target[j], "target_critic" + std::to_string(j + 1), out);
  }
  WriteAdam(l.actor_opt, out);
  for (const auto& opt : l.critic_opt) WriteAdam(opt, out);
}

void DeterministicAgent::ReadState(BinaryReader* in) {
  auto& l = learner_;
  ReadNetwork(&l.actor, "actor", in);
  ReadNetwork(&l.actor_target, "target_actor", in);
  for (size_t j = 0; j < l.critic.size(); ++j) {
    ReadNetwork(&l.critic[j], "critic" + std::to_string(j + 1), in);
    ReadNetwork(&l.target[j], "target_critic" + std::to_string(j + 1), in);
  }
  ReadAdam(&l.actor_opt, "actor optimiser", in);
  for (auto& opt : l.critic_opt) ReadAdam(&opt, "critic optimiser", in);
}

void DeterministicAgent::WritePolicyState(BinaryWriter* out) const {
  WriteNetwork(learner_.actor, "actor", out);
}

void DeterministicAgent::ReadPolicyState(BinaryReader* in) { ReadNetwork(&learner_.actor, "actor", in); }

Td3Agent::Td3Agent(const AgentConfig& config, int observation_dim, int action_dim, Rng& rng)
    : DeterministicAgent(config, observation_dim, action_dim, rng, 2, true, config.policy_delay,
                         "td3") {}

DdpgAgent::DdpgAgent(const AgentConfig& config, int observation_dim, int action_dim, Rng& rng)
    : DeterministicAgent(config, observation_dim, action_dim, rng, 1, false, 1, "ddpg") {}

}  // namespace uavnav::policy

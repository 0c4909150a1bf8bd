// GCC 12.1-12.2 warns "'__Y' is used uninitialized" inside the AVX-512 intrinsics that Eigen's
// vectorised exp/log expand to, depending on inlining (GCC bug 105593, fixed in 12.3): a false
// positive, silenced for the headers of this file only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#include "uavnav/policy/sac.h"
#pragma GCC diagnostic pop

#include <cmath>
#include <stdexcept>
#include <string>

#include "state_io.h"

namespace uavnav::policy {

SacAgent::SacAgent(const AgentConfig& config, int observation_dim, int action_dim, Rng& rng)
    : Agent(config, "sac", observation_dim, action_dim),
      learner_(config, observation_dim, action_dim) {
  learner_.Initialize(rng);
}

void SacAgent::ActInto(const Eigen::Ref<const Observation>& observation, bool deterministic,
                       Rng& rng, Eigen::Ref<Action> action) {
  CheckActSizes(observation, action, observation_dim_, action_dim_);
  learner_.Act(observation, deterministic, rng, action);
}

ActorNetwork SacAgent::DeterministicActor() const {
  // The head is [μ; log σ]: ActInto's deterministic action is tanh(μ), the first action_dim rows.
  return ActorNetworkOf(learner_.actor, action_dim_);
}

void SacAgent::SetUpdateThreads(int threads) {
  Agent::SetUpdateThreads(threads);
  learner_.SetThreads(threads);
}

UpdateInfo SacAgent::UpdateFromReplay(const ReplayBuffer& replay, Rng& rng) {
  if (learner_.threads() == 1) return Agent::UpdateFromReplay(replay, rng);
  // Sample()'s draws, then each thread copies the transitions of its half of the batch.
  replay.SampleSlots(rng, config_.batch_size, &slots_);
  learner_.DrawNoise(rng);
  return Step(batch_, [&](int begin, int count) { replay.Gather(slots_, begin, count, &batch_); });
}

UpdateInfo SacAgent::UpdateOnBatch(const TransitionBatch<float>& batch, Rng& rng) {
  if (batch.size() != config_.batch_size) {
    throw std::invalid_argument("SacAgent::UpdateOnBatch: batch of " +
                                std::to_string(batch.size()) + ", config.batch_size is " +
                                std::to_string(config_.batch_size));
  }
  learner_.DrawNoise(rng);
  return Step(batch, [](int, int) {});
}

template <typename Gather>
UpdateInfo SacAgent::Step(const TransitionBatch<float>& batch, Gather gather) {
  // Checked before any parameter changes, so a divergence leaves the last good state intact.
  auto accept = [this](const SacLosses& losses) {
    if (!std::isfinite(losses.critic)) ThrowDiverged("critic loss", losses.critic);
    if (!std::isfinite(losses.actor)) ThrowDiverged("actor loss", losses.actor);
    if (!std::isfinite(losses.alpha)) ThrowDiverged("alpha loss", losses.alpha);
  };
  const SacLosses losses = learner_.Update(batch, gather, learning_rate_scale_, accept);
  ++update_steps_;
  UpdateInfo info;
  info.critic_loss = losses.critic;
  info.actor_loss = losses.actor;
  info.alpha_loss = losses.alpha;
  info.alpha = alpha();
  info.actor_updated = true;
  return info;
}

bool SacAgent::ParametersFinite() const {
  const auto& l = learner_;
  bool ok = l.actor.parameters().allFinite() && l.log_alpha.allFinite();
  for (int j = 0; j < 2; ++j)
    ok = ok && l.critic[j].parameters().allFinite() && l.target[j].parameters().allFinite();
  return ok;
}

void SacAgent::WriteState(BinaryWriter* out) const {
  const auto& l = learner_;
  WriteNetwork(l.actor, "actor", out);
  for (int j = 0; j < 2; ++j) {
    WriteNetwork(l.critic[j], "critic" + std::to_string(j + 1), out);
    WriteNetwork(l.target[j], "target_critic" + std::to_string(j + 1), out);
  }
  WriteAdam(l.actor_opt, out);
  for (int j = 0; j < 2; ++j) WriteAdam(l.critic_opt[j], out);
  out->PutVector(l.log_alpha);
  WriteAdam(l.alpha_opt, out);
}

void SacAgent::ReadState(BinaryReader* in) {
  auto& l = learner_;
  ReadNetwork(&l.actor, "actor", in);
  for (int j = 0; j < 2; ++j) {
    ReadNetwork(&l.critic[j], "critic" + std::to_string(j + 1), in);
    ReadNetwork(&l.target[j], "target_critic" + std::to_string(j + 1), in);
  }
  ReadAdam(&l.actor_opt, "actor optimiser", in);
  for (int j = 0; j < 2; ++j) ReadAdam(&l.critic_opt[j], "critic optimiser", in);
  in->GetVectorInto(&l.log_alpha, "log_alpha");
  ReadAdam(&l.alpha_opt, "alpha optimiser", in);
}

void SacAgent::WritePolicyState(BinaryWriter* out) const { WriteNetwork(learner_.actor, "actor", out); }

void SacAgent::ReadPolicyState(BinaryReader* in) { ReadNetwork(&learner_.actor, "actor", in); }

}  // namespace uavnav::policy

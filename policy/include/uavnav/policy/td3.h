#pragma once
/**
 * @file
 * TD3 and DDPG agents, the paper's comparison baselines (same sizes, buffer and batch).
 */

#include "uavnav/policy/agent.h"
#include "uavnav/policy/td3_learner.h"

namespace uavnav::policy {

/**
 * A deterministic-policy actor-critic: TD3 (twin critics, policy delay, target smoothing) or,
 * with one critic, delay 1 and no smoothing, DDPG. In float32.
 */
class DeterministicAgent : public Agent {
 public:
  void ActInto(const Eigen::Ref<const Observation>& observation, bool deterministic, Rng& rng,
               Eigen::Ref<Action> action) override;
  /** The actor's layers (tanh of its output is the action). */
  ActorNetwork DeterministicActor() const override;
  UpdateInfo UpdateOnBatch(const TransitionBatch<float>& batch, Rng& rng) override;
  bool ParametersFinite() const override;

  /** The underlying networks and optimisers (read-only). */
  const Td3Learner<float>& learner() const { return learner_; }

 protected:
  /**
   * TD3 is (2 critics, target policy smoothing, config.policy_delay), DDPG (1, none, 1);
   * `algorithm` names it in checkpoints and messages. The networks are initialised from `rng`.
   */
  DeterministicAgent(const AgentConfig& config, int observation_dim, int action_dim, Rng& rng,
                     int num_critics, bool smoothing, int policy_delay, const char* algorithm);
  void WriteState(BinaryWriter* out) const override;
  void ReadState(BinaryReader* in) override;
  void WritePolicyState(BinaryWriter* out) const override;
  void ReadPolicyState(BinaryReader* in) override;

 private:
  Td3Learner<float> learner_;
  int policy_delay_;
};

/** TD3: twin critics, actor and targets every config.policy_delay updates, target smoothing. */
class Td3Agent : public DeterministicAgent {
 public:
  /** @throws std::invalid_argument on an invalid config or dims < 1. */
  Td3Agent(const AgentConfig& config, int observation_dim, int action_dim, Rng& rng);
};

/** DDPG: one critic, actor and targets every update, no target smoothing. */
class DdpgAgent : public DeterministicAgent {
 public:
  /** @throws std::invalid_argument on an invalid config or dims < 1. */
  DdpgAgent(const AgentConfig& config, int observation_dim, int action_dim, Rng& rng);
};

}  // namespace uavnav::policy

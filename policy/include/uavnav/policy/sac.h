#pragma once
/**
 * @file
 * Soft Actor-Critic agent (paper §2.2, Eqs. 1-7; Table 2 defaults).
 */

#include <vector>

#include "uavnav/policy/agent.h"
#include "uavnav/policy/sac_learner.h"

namespace uavnav::policy {

/**
 * SAC with twin critics and target critics, a tanh-squashed Gaussian actor and automatic
 * temperature, in float32. See SacLearner for the mathematics.
 */
class SacAgent : public Agent {
 public:
  /**
   * An agent with weights initialised from `rng`.
   * @throws std::invalid_argument on an invalid config or dims < 1.
   */
  SacAgent(const AgentConfig& config, int observation_dim, int action_dim, Rng& rng);

  double alpha() const override { return static_cast<double>(learner_.alpha()); }
  void ActInto(const Eigen::Ref<const Observation>& observation, bool deterministic, Rng& rng,
               Eigen::Ref<Action> action) override;
  /** The actor's layers, its output layer cut to the mean rows. */
  ActorNetwork DeterministicActor() const override;
  UpdateInfo UpdateOnBatch(const TransitionBatch<float>& batch, Rng& rng) override;
  bool ParametersFinite() const override;
  /** 2: the batch's two halves run on two threads (deterministic; see SacLearner::SetThreads). */
  void SetUpdateThreads(int threads) override;

  /** The underlying networks and optimisers (read-only). */
  const SacLearner<float>& learner() const { return learner_; }

 protected:
  UpdateInfo UpdateFromReplay(const ReplayBuffer& replay, Rng& rng) override;
  void WriteState(BinaryWriter* out) const override;
  void ReadState(BinaryReader* in) override;
  void WritePolicyState(BinaryWriter* out) const override;
  void ReadPolicyState(BinaryReader* in) override;

 private:
  // The update on `batch` (gather: see SacLearner::ComputeGradients), with the divergence
  // checks before any parameter changes.
  template <typename Gather>
  UpdateInfo Step(const TransitionBatch<float>& batch, Gather gather);

  SacLearner<float> learner_;
  std::vector<int> slots_;  // the replay slots of a two-thread update's batch
};

}  // namespace uavnav::policy

#pragma once
/**
 * @file
 * A trained agent (SAC, TD3, DDPG checkpoint) as a Controller.
 */

#include <memory>
#include <string>

#include "uavnav/hybrid/controller.h"
#include "uavnav/policy/agent.h"

namespace uavnav::hybrid {

/**
 * Flies a checkpointed agent: the policy mean (deterministic, the default) or, for SAC, a
 * sample of its tanh-Gaussian seeded by the episode seed.
 */
class PolicyController : public Controller {
 public:
  /**
   * Loads the agent of `checkpoint_path`.
   * @throws policy::CheckpointError naming the file when it is missing, corrupt or mismatched.
   */
  explicit PolicyController(const std::string& checkpoint_path, bool deterministic = true);

  std::string name() const override { return agent_->algorithm(); }
  /**
   * @throws std::invalid_argument naming the file when the agent's observation size is not the
   * context's observation type's.
   */
  void Reset(const PerceivedState& state, const FlightContext& context, uint64_t seed) override;
  policy::Action Act(const ControlInput& input) override;
  /** Loads the checkpoint again: agents keep per-instance workspaces. */
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<PolicyController>(path_, deterministic_);
  }
  /** The policy reads its observation only: no track. */
  double track_range_m() const override { return 0.0; }

  /** The checkpoint's metadata (env settings it was trained with). */
  const policy::Metadata& metadata() const { return metadata_; }
  /** The loaded agent. */
  const policy::Agent& agent() const { return *agent_; }

 private:
  std::string path_;
  bool deterministic_;
  policy::Metadata metadata_;  // before agent_: the agent's loading fills it
  std::unique_ptr<policy::Agent> agent_;
  policy::Rng rng_{0};
  policy::Action action_;
};

}  // namespace uavnav::hybrid

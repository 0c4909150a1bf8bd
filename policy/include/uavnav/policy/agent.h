#pragma once
/**
 * @file
 * The common agent interface over SAC, TD3 and DDPG, its configuration and the factory.
 *
 * Hybrid and user code hold a std::unique_ptr<Agent> and never need to know which algorithm
 * is inside: act, update from a replay buffer, save and load.
 */

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "uavnav/policy/actor_network.h"
#include "uavnav/policy/checkpoint.h"
#include "uavnav/policy/environment.h"
#include "uavnav/policy/random.h"
#include "uavnav/policy/replay_buffer.h"

namespace uavnav::policy {

/** Hyperparameters of every agent (fields an algorithm does not use are ignored). */
struct AgentConfig {
  /** "sac", "td3" or "ddpg". */
  std::string algorithm = "sac";
  /** Actor hidden layer sizes (paper §3.2: 2 x 256 ReLU). */
  std::vector<int> actor_hidden = {256, 256};
  /** Critic hidden layer sizes. */
  std::vector<int> critic_hidden = {256, 256};
  /** Initial actor learning rate (scaled by the LR schedule). */
  double actor_lr = 3e-4;
  /** Initial critic learning rate (scaled by the LR schedule). */
  double critic_lr = 3e-4;
  /** Initial temperature learning rate, SAC (scaled by the LR schedule). */
  double alpha_lr = 3e-4;
  /** Discount factor γ (Table 2). */
  double gamma = 0.99;
  /** Soft target update factor τ (Table 2). */
  double tau = 0.005;
  /** Minibatch size (Table 2). */
  int batch_size = 128;
  /** Initial temperature α, SAC (Table 2). */
  double initial_alpha = 0.2;
  /** Tune α toward the target entropy (Eq. 7); when false α stays at initial_alpha. */
  bool auto_alpha = true;
  /** Target entropy Ĥ per action dimension: Ĥ = target_entropy_per_dim * |A| (paper: -1). */
  double target_entropy_per_dim = -1.0;
  /** Lower clamp of the actor's log σ head (paper §3.2). */
  double log_std_min = -20.0;
  /** Upper clamp of the actor's log σ head (paper §3.2). */
  double log_std_max = 2.0;
  /** TD3: actor and target updates every this many critic updates. */
  int policy_delay = 2;
  /** TD3: standard deviation of the target policy smoothing noise. */
  double target_noise = 0.2;
  /** TD3: clip of the target policy smoothing noise. */
  double target_noise_clip = 0.5;

  /** @throws std::invalid_argument naming the first bad field and its value. */
  void Validate() const;
};

/** A non-finite loss stopped an update; the message names the algorithm and update step. */
class DivergenceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** Losses and temperature of one update (for logging and divergence checks). */
struct UpdateInfo {
  double critic_loss = 0.0;    ///< critic loss (sum over the critics)
  double actor_loss = 0.0;     ///< actor loss (0 on TD3 steps without an actor update)
  double alpha_loss = 0.0;     ///< temperature loss, SAC
  double alpha = 0.0;          ///< temperature after the update, SAC (0 otherwise)
  bool actor_updated = false;  ///< whether this step updated the actor
};

/**
 * An off-policy continuous-control agent: actions in [-1, 1]^action_dim.
 *
 * Not thread-safe: Act and Update use internal preallocated workspaces.
 */
class Agent {
 public:
  virtual ~Agent() = default;

  /** "sac", "td3" or "ddpg". */
  const std::string& algorithm() const { return config_.algorithm; }
  /** The configuration in force. */
  const AgentConfig& config() const { return config_; }
  /** Observation size. */
  int observation_dim() const { return observation_dim_; }
  /** Action size. */
  int action_dim() const { return action_dim_; }
  /** Gradient updates performed so far. */
  int64_t update_steps() const { return update_steps_; }
  /** Current temperature α (SAC), 0 for deterministic-policy agents. */
  virtual double alpha() const { return 0.0; }
  /** Current multiplier of the initial learning rates (the LR schedule's λ). */
  double learning_rate_scale() const { return learning_rate_scale_; }
  /** Sets the LR multiplier λ: each optimiser then steps with lr0 · λ. @throws if λ <= 0. */
  void SetLearningRateScale(double scale);
  /**
   * Threads an update may use, 1 (default) or 2. SAC runs its two critics on two threads;
   * TD3 and DDPG stay on one. Results are bit-identical for either count; not saved in
   * checkpoints (a runtime setting, like the thread count of an evaluation).
   * @throws std::invalid_argument for other values.
   */
  virtual void SetUpdateThreads(int threads);

  /**
   * Writes the policy's action for `observation` into `action` (size action_dim()).
   * deterministic: the policy mean (SAC: tanh(μ)); otherwise SAC samples its tanh-Gaussian
   * with `rng`, and TD3/DDPG return their deterministic action (exploration noise is the
   * caller's, see ExplorationSchedule). No allocation.
   * @throws std::invalid_argument on wrong sizes.
   */
  virtual void ActInto(const Eigen::Ref<const Observation>& observation, bool deterministic,
                       Rng& rng, Eigen::Ref<Action> action) = 0;

  /** Convenience form of ActInto returning a new vector. */
  Action Act(const Eigen::Ref<const Observation>& observation, bool deterministic, Rng& rng);

  /**
   * The deterministic action (ActInto with deterministic = true) as plain layers, copied out of
   * the actor: what the ONNX and C exports write (see ActorNetwork).
   */
  virtual ActorNetwork DeterministicActor() const = 0;

  /**
   * One gradient step on a minibatch of config().batch_size drawn from `replay` with `rng`.
   * @throws DivergenceError naming the update step when a loss is not finite; the
   *         parameters are then left as they were before this call.
   * @throws std::logic_error when the replay buffer is empty or has other dimensions.
   */
  UpdateInfo Update(const ReplayBuffer& replay, Rng& rng);

  /** One gradient step on the given batch (its size must be config().batch_size). */
  virtual UpdateInfo UpdateOnBatch(const TransitionBatch<float>& batch, Rng& rng) = 0;

  /**
   * Saves the agent alone (networks, targets, optimiser moments, α, counters, metadata).
   * @throws CheckpointError when the file cannot be written.
   */
  void Save(const std::string& path, const Metadata& metadata = {}) const;

  /**
   * Restores an agent saved by Save() (or by Trainer::SaveCheckpoint). The algorithm,
   * dimensions and hidden sizes must match this agent; the other config fields stay this
   * agent's (so a resumed run may change e.g. the learning rate; ReadCheckpointInfo() shows the
   * file's). Returns the metadata stored with it.
   * @throws CheckpointError naming the file on any corruption or mismatch. File-level damage
   *         (size, magic, version, CRC) and dimension mismatches are detected before anything
   *         is changed; LoadAgent() is all-or-nothing in every case.
   */
  Metadata Load(const std::string& path);

  /**
   * Saves only what acting needs: config, dimensions, metadata and the actor's weights — no
   * critics, targets, optimiser moments or trainer state (about a tenth of Save()'s file for
   * 2 x 256 networks). LoadAgent() reads it back as a policy-only agent that acts exactly as this
   * one; such an agent cannot be trained or saved whole.
   * @throws CheckpointError when the file cannot be written.
   */
  void SavePolicy(const std::string& path, const Metadata& metadata = {}) const;

  /** True for an agent loaded from a SavePolicy() file: it acts, Update() and Save() refuse. */
  bool policy_only() const { return policy_only_; }

  /** Appends the agent section (config, dims, metadata, all state) to a checkpoint payload. */
  void WriteSection(BinaryWriter* out, const Metadata& metadata) const;
  /** Reads an agent section into this agent and returns its metadata. @throws CheckpointError. */
  Metadata ReadSection(BinaryReader* in);
  /** ReadSection of a SavePolicy() file when `policy_only` (the actor alone). */
  Metadata ReadSectionAs(BinaryReader* in, bool policy_only);

  /** True when every network parameter (targets included) is finite. */
  virtual bool ParametersFinite() const = 0;

  /** A bit-exact fingerprint (CRC-32) of all learnable state, for tests and logs. */
  uint32_t StateChecksum() const;

 protected:
  /** Validates `config` and records `algorithm` (overriding config.algorithm). */
  Agent(const AgentConfig& config, const char* algorithm, int observation_dim, int action_dim);
  /** Writes the algorithm's networks, optimisers and scalars. */
  virtual void WriteState(BinaryWriter* out) const = 0;
  /** Reads what WriteState wrote (dimensions already checked). */
  virtual void ReadState(BinaryReader* in) = 0;
  /** Writes what acting needs (the actor network) for SavePolicy(). */
  virtual void WritePolicyState(BinaryWriter* out) const = 0;
  /** Reads what WritePolicyState wrote. */
  virtual void ReadPolicyState(BinaryReader* in) = 0;
  /**
   * Update() after its checks: draws the minibatch from `replay` with `rng` and updates on it
   * (the default: ReplayBuffer::Sample into batch_, then UpdateOnBatch). An algorithm may fill
   * the batch its own way (SAC with two threads gathers each half on its own thread), with the
   * same draws from `rng`.
   */
  virtual UpdateInfo UpdateFromReplay(const ReplayBuffer& replay, Rng& rng);
  /** Throws the divergence error for the current update step. */
  [[noreturn]] void ThrowDiverged(const char* what, double value) const;

  /** The validated configuration (config()). */
  AgentConfig config_;
  /** Observation size (observation_dim()). */
  int observation_dim_;
  /** Action size (action_dim()). */
  int action_dim_;
  /** Gradient updates performed so far (update_steps()); each update increments it. */
  int64_t update_steps_ = 0;
  /** The LR multiplier λ (learning_rate_scale()). */
  double learning_rate_scale_ = 1.0;
  /** Loaded from a SavePolicy() file (policy_only()). */
  bool policy_only_ = false;
  /** The sampled minibatch, reused by every Update(). */
  TransitionBatch<float> batch_;

 private:
  // The section's fields before the state: marker, config, dims, counters, metadata.
  void WriteHeader(BinaryWriter* out, const Metadata& metadata) const;
};

/**
 * Creates an agent by config.algorithm ("sac", "td3", "ddpg") with weights initialised from
 * `rng` (PyTorch's default initialisation).
 * @throws std::invalid_argument on an unknown algorithm, an invalid config or dims < 1.
 */
std::unique_ptr<Agent> MakeAgent(const AgentConfig& config, int observation_dim, int action_dim,
                                 Rng& rng);

/** What a checkpoint holds, readable without knowing the algorithm in advance. */
struct CheckpointInfo {
  AgentConfig config;        ///< the agent's configuration (algorithm, sizes, hyperparameters)
  int observation_dim = 0;   ///< observation size
  int action_dim = 0;        ///< action size
  int64_t update_steps = 0;  ///< gradient updates done
  Metadata metadata;         ///< free-form metadata
  bool has_trainer_state = false;  ///< written by Trainer::SaveCheckpoint (resumable)
  bool policy_only = false;        ///< written by Agent::SavePolicy (actor only, not trainable)
};

/** Reads the header fields of a checkpoint. @throws CheckpointError naming the file. */
CheckpointInfo ReadCheckpointInfo(const std::string& path);

/**
 * Creates the agent a checkpoint (or a SavePolicy() file) describes and loads it; `metadata`
 * (optional) receives its metadata. @throws CheckpointError naming the file.
 */
std::unique_ptr<Agent> LoadAgent(const std::string& path, Metadata* metadata = nullptr);

/**
 * Writes the policy of checkpoint `checkpoint_path` (a model, best model or resumable
 * checkpoint) with its metadata to `policy_path` (Agent::SavePolicy).
 * @throws CheckpointError naming the file that cannot be read or written.
 */
void ExportPolicy(const std::string& checkpoint_path, const std::string& policy_path);

}  // namespace uavnav::policy

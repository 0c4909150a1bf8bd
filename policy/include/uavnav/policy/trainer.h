#pragma once
/**
 * @file
 * A generic off-policy training loop for any Environment, and deterministic evaluation.
 */

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "uavnav/policy/agent.h"
#include "uavnav/policy/environment.h"
#include "uavnav/policy/random.h"
#include "uavnav/policy/replay_buffer.h"
#include "uavnav/policy/schedules.h"

namespace uavnav::policy {

/** Settings of the training loop (the agent's own hyperparameters are in AgentConfig). */
struct TrainerConfig {
  /** Seed of the trainer's generator and of the episode seeds (episode k: MixSeed(seed, k)). */
  uint64_t seed = 0;
  /** Replay buffer capacity in transitions (Table 2: 100 000). */
  int replay_capacity = 100000;
  /** Environment steps with uniform random actions, and no updates, before learning starts. */
  int64_t learning_starts = 1000;
  /**
   * Keep the learning_starts warmup transitions (e.g. a demonstrator's, see Train's warmup)
   * in the replay buffer for the whole run instead of letting them age out (DQfD-style).
   * Needs learning_starts < replay_capacity.
   */
  bool keep_warmup = false;
  /** Threads per gradient update, 1 or 2 (Agent::SetUpdateThreads; bit-identical results). */
  int update_threads = 1;
  /** Gradient updates after every environment step once learning has started. */
  int updates_per_step = 1;
  /** The paper's ε-greedy + Gaussian exploration. */
  ExplorationConfig exploration;
  /** The LambdaLR learning-rate schedule (per episode). */
  LrScheduleConfig lr_schedule;

  /** @throws std::invalid_argument naming the first bad field and its value. */
  void Validate() const;
};

/** What the trainer reports after every episode (DESIGN §7's CSV derives from it). */
struct EpisodeStats {
  int64_t episode = 0;          ///< index of the finished episode (0-based)
  int64_t env_steps = 0;        ///< environment steps so far, this episode included
  double episode_return = 0.0;  ///< undiscounted sum of rewards
  int length = 0;               ///< steps in this episode
  bool terminated = false;      ///< ended in a terminal state
  bool truncated = false;       ///< ended by the time limit
  double epsilon = 0.0;         ///< ε used in this episode
  double noise_sigma = 0.0;     ///< exploration noise σ used in this episode
  double learning_rate = 0.0;   ///< actor learning rate used in this episode (lr_0 · λ)
  double alpha = 0.0;           ///< agent temperature at the episode end (SAC; 0 otherwise)
  double wall_seconds = 0.0;    ///< training wall-clock time so far (across resumes)
  int64_t update_steps = 0;     ///< agent gradient updates so far
  UpdateInfo last_update;       ///< losses of the episode's last update (zeros if none)
};

/** When Train stops (absolute totals, so that a resumed run stops where the original would). */
struct TrainLimits {
  /** Stop at the end of the first episode that reaches this many environment steps in total. */
  int64_t max_env_steps = std::numeric_limits<int64_t>::max();
  /** Stop once this many episodes have finished in total. */
  int64_t max_episodes = std::numeric_limits<int64_t>::max();
};

/**
 * Runs episodes of an Environment with an Agent: exploration, replay, updates, schedules.
 *
 * Holds everything besides the agent that a bit-exact resume needs: replay buffer, generator,
 * episode and step counters. Train() always stops at an episode boundary, which is where
 * checkpoints are taken (the environment's internal state is not part of a checkpoint).
 */
class Trainer {
 public:
  /** Called after every episode; return false to stop training after it. */
  using EpisodeCallback = std::function<bool(const EpisodeStats&)>;
  /**
   * Chooses the action for the current observation during the first learning_starts steps,
   * instead of uniform random actions (e.g. a demonstrator whose transitions seed the replay
   * buffer). Must write an action in [-1, 1]^action_dim.
   */
  using WarmupPolicy = std::function<void(const Observation& observation, Eigen::Ref<Action> action)>;

  /** @throws std::invalid_argument on an invalid config or dims < 1. */
  Trainer(const TrainerConfig& config, int observation_dim, int action_dim);

  /**
   * Trains until `limits` (or the callback) stop it. Before learning_starts steps: uniform
   * random actions (or `warmup`'s); after: agent sample + exploration, `updates_per_step`
   * updates per step.
   * Bootstraps through truncation, not termination (stores `terminated` only).
   * @throws std::invalid_argument when env and agent dimensions differ from the trainer's.
   * @throws DivergenceError naming episode, env step and update step on a non-finite loss.
   */
  void Train(Environment& env, Agent& agent, const TrainLimits& limits,
             const EpisodeCallback& on_episode = {}, const WarmupPolicy& warmup = {});

  /**
   * One file with the agent (as Agent::Save) and the trainer state: counters, generator,
   * wall time and the replay buffer. Written atomically.
   * @throws CheckpointError when it cannot be written.
   */
  void SaveCheckpoint(const std::string& path, const Agent& agent,
                      const Metadata& metadata = {}) const;

  /**
   * Restores agent and trainer from SaveCheckpoint's file; returns its metadata.
   * @throws CheckpointError naming the file on corruption, a mismatch, or a file without
   *         trainer state (an Agent::Save file).
   */
  Metadata LoadCheckpoint(const std::string& path, Agent* agent);

  /** Finished episodes. */
  int64_t episode() const { return episode_; }
  /** Environment steps taken. */
  int64_t env_steps() const { return env_steps_; }
  /** Training wall time so far, seconds (across resumes). */
  double wall_seconds() const { return wall_seconds_; }
  /** The replay buffer. */
  const ReplayBuffer& replay() const { return replay_; }
  /** The trainer's generator (actions, exploration, minibatches). */
  const Rng& rng() const { return rng_; }
  /** The configuration. */
  const TrainerConfig& config() const { return config_; }
  /** The exploration schedule. */
  const ExplorationSchedule& exploration() const { return exploration_; }
  /** The learning-rate schedule. */
  const LrSchedule& lr_schedule() const { return lr_schedule_; }

 private:
  TrainerConfig config_;
  ExplorationSchedule exploration_;
  LrSchedule lr_schedule_;
  ReplayBuffer replay_;
  Rng rng_;
  int64_t episode_ = 0;
  int64_t env_steps_ = 0;
  double wall_seconds_ = 0.0;
};

/** Returns of a deterministic evaluation. */
struct EvaluationResult {
  std::vector<double> returns;  ///< per episode
  std::vector<int> lengths;     ///< per episode
  double mean_return = 0.0;     ///< mean of returns
};

/**
 * Runs `episodes` episodes with the policy mean (Act deterministic), episode i seeded
 * MixSeed(seed, i), and no learning.
 * @throws std::invalid_argument on dimension mismatch or episodes < 1.
 */
EvaluationResult Evaluate(Environment& env, Agent& agent, int episodes, uint64_t seed);

}  // namespace uavnav::policy

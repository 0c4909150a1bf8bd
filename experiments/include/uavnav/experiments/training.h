#pragma once
/**
 * @file
 * Training SAC / TD3 / DDPG on UavNavEnv: config, CSV log, checkpoints, resume.
 */

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/trainer.h"

namespace uavnav::experiments {

/** One scenario of a training mixture (TrainingConfig::scenarios). */
struct TrainingScenario {
  /** The scenario file (a generator such as configs/scenarios/maps_train.yaml). */
  std::string scenario;
  /** Its share of the training episodes: a relative weight (> 0). */
  double weight = 1.0;
  /** Validation episodes flown on it at every checkpoint (seeds kValidationSeed + i, >= 0). */
  int64_t validation_episodes = 0;
};

/**
 * A training run (a YAML file under configs/train/). Relative paths in the file are resolved
 * against the file's own folder.
 */
struct TrainingConfig {
  /**
   * The run's name, recorded in its checkpoints (`train.name`) so that eval, bench and
   * recordings name the method after it (navigator_sac → navigator/sac); default: the config
   * file's stem.
   */
  std::string name;
  /** The training scenario (paper: 5 static + 5 of 8 dynamic per episode). */
  std::string scenario = "configs/scenarios/paper_train.yaml";
  /**
   * A mixture instead of `scenario` (empty: train on `scenario`): each training episode flies
   * the scenario drawn by weight from its own seed, so a run is repeatable and every component
   * is met throughout training (no curriculum); validation flies each component's
   * validation_episodes and pools them (validation_episodes is then unused).
   */
  std::vector<TrainingScenario> scenarios;
  /**
   * Train and validate the policy guided (hybrid::GuidedEnv with GuidanceConfig::For(env)): it
   * observes the look-ahead point of a route on the static map as its goal, as it does when
   * flown with `uavnav eval --guided` or bench `guided: true`.
   */
  bool guided = false;
  /**
   * How best_model.ckpt weighs safety violations (episodes that came within the safety
   * distance): 0 keeps the rule of validation_episodes; w > 0 keeps the validation of the
   * highest success rate − collision rate − w · violation rate (then the rule of
   * validation_episodes).
   */
  double validation_violation_weight = 0.0;
  /**
   * Start from a trained agent's state (networks, targets, optimiser moments, α of a Save()
   * file such as models/navigator_sac.ckpt; it must match agent's algorithm and sizes) instead
   * of fresh weights (empty: fresh). The replay buffer, exploration and the episode count start
   * anew; a resumed run reads its own checkpoint instead.
   */
  std::string init_checkpoint;
  /** The environment config (profile, observation, rewards, limits). */
  std::string env = "configs/env/hybrid.yaml";
  /** Episodes to train (paper: 2000). */
  int64_t episodes = 2000;
  /** Write a resumable checkpoint every this many episodes (and at the end). */
  int64_t checkpoint_every = 100;
  /**
   * Who flies the first trainer.learning_starts steps: empty for uniform random actions (the
   * paper), or a baseline controller name (e.g. rrtstar_tracker) whose demonstrations seed
   * the replay buffer.
   */
  std::string warmup_controller;
  /**
   * At every checkpoint, fly this many validation episodes with the policy mean (seeds
   * kValidationSeed + i: neither training nor test episodes), log them to validation.csv and
   * keep the best policy so far as best_model.ckpt (most successes, then fewest collisions,
   * then highest mean return). 0: no validation.
   */
  int64_t validation_episodes = 0;
  /** Network sizes and hyperparameters (paper §3.2, Table 2). */
  policy::AgentConfig agent;
  /** Replay, learning start, updates per step, exploration, LR schedule, seed. */
  policy::TrainerConfig trainer;

  /** @throws geometry::ConfigError naming the source and the first bad field. */
  void Validate(const std::string& source = "TrainingConfig") const;
};

/**
 * Loads a training config: top-level keys name, scenario, scenarios (a list of maps with keys
 * scenario, weight, validation_episodes), guided, env, episodes, checkpoint_every,
 * validation_episodes, validation_violation_weight, warmup_controller, init_checkpoint, and the
 * sections agent (AgentConfig fields),
 * trainer (seed, replay_capacity, learning_starts, keep_warmup, update_threads,
 * updates_per_step), exploration (ExplorationConfig fields), lr_schedule (LrScheduleConfig).
 * @throws geometry::ConfigError naming the file, key and value.
 */
TrainingConfig LoadTrainingConfig(const std::string& path);

/** Seed of validation episode 0 (training episodes use the trainer's seed, tests 1000000+). */
inline constexpr uint64_t kValidationSeed = 500000;

/** Progress of a training run, after each episode. */
struct TrainingProgress {
  /** The trainer's statistics of the episode just finished. */
  policy::EpisodeStats stats;
  std::string outcome;     ///< success, collision or timeout
  double reward_ma50 = 0;  ///< mean return of the last 50 episodes
  /** Fraction of successes among the last 50 episodes. */
  double success_rate_50 = 0;
  /** Episodes the run trains in all (config.episodes). */
  int64_t total_episodes = 0;
};

/** Files of a training run's output folder. */
struct TrainingOutputs {
  std::string log_csv;         ///< `<out>/train_log.csv` (DESIGN §7 columns)
  std::string checkpoint;      ///< `<out>/checkpoint.ckpt`: agent + trainer state (resumable)
  std::string final_model;     ///< `<out>/model.ckpt`: the agent alone, for eval and bench
  std::string validation_csv;  ///< `<out>/validation.csv`: one row per validation
  std::string best_model;      ///< `<out>/best_model.ckpt`: the best validated agent
  /** The paths for output folder `out_dir` (nothing is created). */
  static TrainingOutputs In(const std::string& out_dir);
};

/**
 * Trains config.agent on UavNavEnv(config.scenario, config.env) for config.episodes episodes,
 * appending one CSV row per episode and checkpointing every config.checkpoint_every episodes
 * (atomically; a crash loses at most that many episodes). With `resume`, continues from
 * `<out>/checkpoint.ckpt` bit-exactly and truncates the log to the checkpoint's episode count.
 * Checkpoints record the env settings (profile, observation, dt, ...) as metadata.
 * @param config the run's settings (LoadTrainingConfig).
 * @param out_dir the output folder (TrainingOutputs::In(out_dir)); created when missing.
 * @param seed_override when >= 0, replaces config.trainer.seed.
 * @param resume continue the run in `out_dir` from its checkpoint.
 * @param progress called after every episode (may be empty).
 * @throws geometry::ConfigError for bad input (config, an out folder holding another run
 * without `resume`), policy::CheckpointError for a bad checkpoint, policy::DivergenceError when
 * a loss becomes non-finite (the last checkpoint stays intact).
 */
void Train(const TrainingConfig& config, const std::string& out_dir, int64_t seed_override,
           bool resume, const std::function<void(const TrainingProgress&)>& progress = {});

}  // namespace uavnav::experiments

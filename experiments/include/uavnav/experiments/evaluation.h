#pragma once
/**
 * @file
 * Evaluation: any controller, optionally supervised, on seeded episodes → metrics.
 */

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavnav/experiments/recording.h"
#include "uavnav/geometry/episode_difficulty.h"
#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/simulated_flight.h"

namespace uavnav::experiments {

/** How to evaluate. */
struct EvaluationConfig {
  /** Number of episodes; episode i is seeded with seed + i. */
  int episodes = 100;
  /** Seed of episode 0. */
  uint64_t seed = 0;
  /** Worker threads (each with its own env, controller copy and supervisor). */
  int threads = 1;
  /** Wrap the controller in the safety supervisor. */
  bool supervisor = false;
  /** The supervisor's settings (used when supervisor is true). */
  hybrid::SupervisorConfig supervisor_config;
  /** Length of the reference path for path_length_ratio, metres; <= 0: not reported. */
  double reference_path_length_m = 0.0;
  /**
   * For a generator scenario (a `layout:` section): plan the reference path of every layout
   * flown (ReferencePathLength on that layout, once per layout) and divide each episode's path
   * by its own layout's reference (EpisodeInfo::reference_path_length_m). Episodes whose layout
   * has no reference (the planner found none) are left out of path_length_ratio. On a fixed
   * scenario, its one reference is planned so and set on every episode (a bench method's own
   * mission).
   */
  bool reference_per_layout = false;
  /** Record episodes 0 .. record_episodes - 1 step by step (EvaluationResult::recordings). */
  int record_episodes = 0;

  /**
   * @throws geometry::ConfigError for episodes < 1, threads < 1, record_episodes < 0, or a bad
   * supervisor config.
   */
  void Validate() const;
};

/** Summary statistics of the per-episode minimum clearance, metres. */
struct ClearanceStats {
  /** Mean over the episodes. */
  double mean = 0.0;
  double p5 = 0.0;  ///< 5th percentile (nearest rank)
  /** Smallest. */
  double min = 0.0;
};

/** The metrics of DESIGN §7 for one method. Rates over success, collision, timeout sum to 1. */
struct Metrics {
  /** Episodes evaluated. */
  int episodes = 0;
  /** Fraction of episodes that reached the goal. */
  double success_rate = 0.0;
  /** Fraction of episodes that ended in a collision. */
  double collision_rate = 0.0;
  /** Episodes in which the clearance was ever below the safety distance. */
  double safety_violation_rate = 0.0;
  /** Fraction of episodes that ran out of steps. */
  double timeout_rate = 0.0;
  /** Mean episode return over all episodes. */
  double mean_return = 0.0;
  /** Mean flown path length of the successful episodes, metres (NaN if none). */
  double mean_path_length = 0.0;
  /**
   * Mean over successful episodes of path length / reference length (their layout's reference
   * for a generator scenario); NaN if not known.
   */
  double path_length_ratio = 0.0;
  /** Mean simulated time of the successful episodes, seconds (NaN if none). */
  double mean_time_to_goal = 0.0;
  /** Statistics of each episode's minimum clearance, metres. */
  ClearanceStats min_clearance;
  /** Supervisor takeovers per episode (0 without the supervisor). */
  double interventions_per_episode = 0.0;
  /** Supervised steps / all steps. */
  double supervised_step_fraction = 0.0;
  /** Wall time per step (controller + supervisor + env) on one core, milliseconds. */
  double ms_per_step = 0.0;
};

/** Everything an evaluation produced. */
struct EvaluationResult {
  /** The metrics over all episodes. */
  Metrics metrics;
  /** Per-episode info, in episode order (independent of the thread count). */
  std::vector<hybrid::EpisodeInfo> episodes;
  /**
   * Each episode's difficulty (geometry/episode_difficulty.h), parallel to `episodes`, taken
   * at its start with DifficultySettingsFor(env config); reference_over_straight uses the
   * reference path_length_ratio uses.
   */
  std::vector<geometry::EpisodeDifficulty> difficulty;
  /** Supervisor counts summed over all threads (zero without the supervisor). */
  hybrid::SupervisorStats supervisor;
  /** The first config.record_episodes episodes, step by step (method left empty). */
  std::vector<EpisodeRecording> recordings;
};

/**
 * The difficulty settings of an env: its UAV radius and horizontal speed limit (the measures'
 * other settings keep their defaults), so that every method flying the same vehicle on an
 * episode reports the same difficulty.
 */
geometry::DifficultySettings DifficultySettingsFor(const hybrid::EnvConfig& env);

/** Called with (episodes done, total) from worker threads, serialised. */
using ProgressCallback = std::function<void(int done, int total)>;

/**
 * Runs `config.episodes` episodes of `controller` (copied per thread with Clone()) on the
 * scenario. Episode i is Reset with seed + i, so every method sees identical episodes, and the
 * results are the same for any thread count (except timing).
 * @throws geometry::ConfigError for a bad config.
 */
EvaluationResult Evaluate(std::shared_ptr<const geometry::Scenario> scenario,
                          const hybrid::EnvConfig& env_config, const hybrid::Controller& controller,
                          const EvaluationConfig& config, const ProgressCallback& progress = {});

/**
 * Metrics of finished episodes (DESIGN §7). path_length_ratio divides each successful
 * episode's path by its own reference_path_length_m when > 0 (per-layout references), else by
 * `reference_length_m`; NaN when no successful episode has a reference.
 */
Metrics ComputeMetrics(const std::vector<hybrid::EpisodeInfo>& episodes, double reference_length_m,
                       double ms_per_step);

/** The metrics as the JSON object of DESIGN §7 (NaN → null). */
nlohmann::ordered_json ToJson(const Metrics& metrics);
/** Supervisor counts as JSON (interventions, per maneuver, per trigger, fallbacks, ...). */
nlohmann::ordered_json ToJson(const hybrid::SupervisorStats& stats);

}  // namespace uavnav::experiments

#pragma once
/**
 * @file
 * `uavnav eval` as one library call (as RunBenchmark is for `bench`): load the scenario,
 * env and controller, plan the reference, evaluate (a shard of) the episodes, write the shard,
 * episode CSV and recording files.
 */

#include <algorithm>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "uavnav/experiments/evaluation.h"
#include "uavnav/experiments/shard.h"

namespace uavnav::experiments {

/** What to evaluate and where to write it (the flags of `uavnav eval`). */
struct EvalRequest {
  /** A baseline name (BaselineControllerNames()); exactly one of controller and checkpoint. */
  std::string controller;
  /** A trained agent's checkpoint. */
  std::string checkpoint;
  /** Scenario YAML file. */
  std::string scenario;
  /** Env config YAML file; empty: hybrid::BuiltInHybridEnvConfig() (configs/env/hybrid.yaml). */
  std::string env;
  /** Whether `env` was chosen by the user: if not, a checkpoint's env settings apply. */
  bool env_given = false;
  /** Route guidance (hybrid::GuidedController): fly a static-map route's look-ahead point. */
  bool guided = false;
  /** Another start for the scenario (geometry::Scenario::WithMission), metres. */
  std::optional<Eigen::Vector3d> start;
  /** Another goal for the scenario, metres. */
  std::optional<Eigen::Vector3d> goal;
  /** A disturbances file (hybrid::LoadDisturbances) replacing the env's block, or empty. */
  std::string disturbances;
  /** Supervisor config YAML (empty: the built-in defaults); used with evaluation.supervisor. */
  std::string supervisor_config;
  /** Episodes, seed, threads, supervisor on/off, record_episodes (reference fields are set here).
   */
  EvaluationConfig evaluation;
  /** Plan the RRT* reference (per layout on a generated suite); off: path_length_ratio is null. */
  bool reference = true;
  /** The share of the episodes to run (the whole run by default). */
  ShardSpec shard;
  /** Shard file to write (required with a shard count > 1), or empty. */
  std::string out;
  /** Per-episode CSV to write (unsharded runs only), or empty. */
  std::string episodes_csv;
  /** Recording to write (unsharded runs only; evaluation.record_episodes of them), or empty. */
  std::string record;
};

/**
 * What a user gives to evaluate: the flags of `uavnav eval` (whose defaults these are; files are
 * paths, relative ones from the working directory) or the arguments of uavnav.evaluate().
 * MakeEvalRequest checks them and makes the EvalRequest.
 */
struct EvalOptions {
  /** A baseline name (BaselineControllerNames()); exactly one of controller and checkpoint. */
  std::string controller;
  /** A trained agent's checkpoint. */
  std::string checkpoint;
  /** Scenario YAML file. */
  std::string scenario = "configs/scenarios/paper_test.yaml";
  /**
   * Env config YAML file; empty (the default): the built-in values of configs/env/hybrid.yaml
   * (hybrid::BuiltInHybridEnvConfig), whatever the working directory.
   */
  std::string env;
  /** Whether `env` was chosen by the user: if not, a checkpoint's env settings apply. */
  bool env_given = false;
  /** Route guidance (`--guided`): fly a static-map route's look-ahead point as the goal. */
  bool guided = false;
  /** Another start for the scenario (`--start x,y,z`), metres. */
  std::optional<Eigen::Vector3d> start;
  /** Another goal for the scenario (`--goal x,y,z`), metres. */
  std::optional<Eigen::Vector3d> goal;
  /**
   * A disturbances file (`--disturbances F.yaml`, DESIGN §12) replacing the env's
   * `disturbances:` block (also a checkpoint's env), or empty.
   */
  std::string disturbances;
  /** Wrap the controller in the safety supervisor. */
  bool supervisor = false;
  /** Supervisor config YAML (empty: the built-in defaults). */
  std::string supervisor_config;
  /** Number of episodes; episode i is seeded with seed + i. */
  int episodes = 100;
  /** Seed of episode 0 (the test episodes start at 1000000). */
  uint64_t seed = 1000000;
  /** Worker threads (results do not depend on it). */
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  /** Plan the RRT* reference path (per layout on a generated suite). */
  bool reference = true;
  /** "K/N": run only share K of N of the episodes (0 <= K < N; needs out), or empty. */
  std::string shard;
  /** Shard file to write, or empty. */
  std::string out;
  /** Per-episode CSV to write (not with a shard of several), or empty. */
  std::string episodes_csv;
  /** Recording to write (not with a shard of several), or empty. */
  std::string record;
  /** How many episodes `record` keeps (>= 1; at most `episodes`). */
  int record_episodes = 20;
  /** Whether record_episodes was given (it then needs `record`). */
  bool record_episodes_given = false;
};

/**
 * Checks `options`, before any work is done, and makes the request RunEval takes: exactly one
 * of controller and checkpoint; a shard "K/N" needs out, and a shard of several writes neither
 * episodes_csv nor record; record_episodes >= 1, given only with record; the folder of every
 * output file exists. The errors name the options as `function` takes them: the flags of
 * `uavnav eval` when it is empty ("command line: --shard: needs --out SHARD.json to write the
 * shard to"), else that function's arguments ("evaluate: give exactly one of controller and
 * checkpoint").
 * @throws core::ConfigError naming the option and the bad value.
 */
EvalRequest MakeEvalRequest(const EvalOptions& options, const std::string& function = "");

/** What RunEval produced. */
struct EvalRun {
  /** The method name, e.g. "hybrid/sac+supervisor". */
  std::string name;
  /** The (shard's) episodes with the header of the eval. */
  EvalShard shard;
  /** The metrics of the whole run (meaningful when the request's shard count is 1). */
  EvaluationResult result;
};

/**
 * The method name of an evaluated controller: a checkpoint's training name (`train.name`,
 * recorded since training configs have a `name`: "navigator_sac" → "navigator/sac"), else
 * "<profile>/<controller>" ("hybrid/sac", "hybrid/rrtstar_tracker"); "+supervisor" appended
 * when supervised.
 */
std::string MethodName(const hybrid::EnvConfig& env, const hybrid::Controller& flyer,
                       bool supervisor);

/**
 * Runs an evaluation: everything `uavnav eval` does except parsing flags and printing.
 * Every file is loaded and checked before the first episode; outputs are written atomically.
 * `progress(done, total)` is called as episodes finish.
 * @throws core::ConfigError for bad input (file, key, value); the first exception of any
 *   evaluation worker.
 */
EvalRun RunEval(const EvalRequest& request, const std::function<void(int, int)>& progress = {});

/**
 * The JSON of DESIGN §7 that `uavnav eval --json` (and `uavnav merge --json`) prints for a whole
 * run: method, scenario, seed, reference_path_length (null when not planned), "reference":
 * "per_layout" on a generated suite, metrics and, with the supervisor, its counts.
 */
nlohmann::ordered_json EvalSummaryJson(const EvalShard& run, const EvaluationResult& result);

/**
 * Writes the per-episode CSV (episode_csv.h: EpisodeCsvHeader + one row per episode, with its
 * difficulty), atomically.
 */
void WriteEpisodesCsv(const std::string& path, const std::string& method,
                      const EvaluationResult& result);

}  // namespace uavnav::experiments

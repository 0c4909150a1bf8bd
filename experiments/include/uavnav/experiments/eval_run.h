#pragma once
/**
 * @file
 * `uavnav eval` as one library call (as RunBenchmark is for `bench`): load the scenario,
 * env and controller, plan the reference, evaluate (a shard of) the episodes, write the shard,
 * episode CSV and recording files.
 */

#include <cstdint>
#include <functional>
#include <string>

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
  /** Env config YAML file. */
  std::string env;
  /** Whether `env` was chosen by the user: if not, a checkpoint's env settings apply. */
  bool env_given = false;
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

/** Writes the per-episode CSV (EpisodeCsvHeader + one row per episode), atomically. */
void WriteEpisodesCsv(const std::string& path, const std::string& method,
                      const std::vector<hybrid::EpisodeInfo>& episodes);

}  // namespace uavnav::experiments

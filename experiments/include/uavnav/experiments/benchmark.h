#pragma once
/**
 * @file
 * The comparison benchmark: every method on the same test episodes (DESIGN §7).
 */

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uavnav/experiments/evaluation.h"
#include "uavnav/hybrid/disturbances.h"

namespace uavnav::experiments {

/** One compared method: a baseline controller or a checkpoint, in an env, maybe supervised. */
struct BenchMethod {
  /** Row name, e.g. "paper/sac" or "hybrid/sac+supervisor". */
  std::string name;
  /** A baseline controller name (straight, random, potential_field, rrtstar_tracker), or empty. */
  std::string controller;
  /**
   * A trained agent (model.ckpt, or a policy file of `uavnav export`), or empty. Exactly one of
   * controller and checkpoint is set. With `seeds`, a pattern holding "{seed}" (one file per
   * training seed, see SeedCheckpoint).
   */
  std::string checkpoint;
  /**
   * Training seeds (YAML `seeds: [1, 2, 3]`), one checkpoint each; empty for one checkpoint or
   * a baseline. The method's rates are then over all seeds' episodes, with bootstrap intervals
   * across seeds in summary.json (DESIGN §11).
   */
  std::vector<int64_t> seeds;
  /** The env config; for checkpoints the file's profile/observation metadata override it. */
  std::string env;
  /** Wrap in the safety supervisor. */
  bool supervisor = false;
  /**
   * Route guidance (hybrid::GuidedController, DESIGN §14): the controller flies the look-ahead
   * point of a route planned on the static map as its goal (YAML `guided: true`).
   */
  bool guided = false;
  /**
   * Fly only the suite's first this many episodes (a costly baseline, e.g. the RRT* tracker on
   * long missions); 0: all of them. Its rates are then over those episodes (its row says how
   * many).
   */
  int episodes = 0;
  /**
   * Another start for this method (YAML `start: [x, y, z]`, metres), as `uavnav eval --start`
   * gives one: geometry::Scenario::WithMission, checked when the config loads; none: the
   * scenario's. The method then has its own reference path (per layout on a generator).
   */
  std::optional<Eigen::Vector3d> start;
  /** Another goal for this method (YAML `goal: [x, y, z]`, metres); none: the scenario's. */
  std::optional<Eigen::Vector3d> goal;
  /**
   * Disturbances (DESIGN §12) replacing the env's block: YAML `disturbances:` holds a file
   * (relative to the bench config) or the block inline, e.g. `{wind: 1.5}`; unset: the env's.
   */
  std::optional<hybrid::DisturbanceConfig> disturbances;
};

/** A benchmark run (configs/bench.yaml). Relative paths resolve against the file's folder. */
struct BenchConfig {
  /** The test scenario file. */
  std::string scenario;
  /** Test episodes per method (and per seed of a seeded method). */
  int episodes = 2000;
  /** Seed of test episode 0 (test episodes start at 1000000). */
  uint64_t seed = 1000000;
  /** Supervisor config of the supervised methods; empty: the built-in defaults. */
  std::string supervisor_config;
  /** The methods to compare, in file order. */
  std::vector<BenchMethod> methods;
  /** Record the first K episodes of every method into `<out>/recordings/bench.json` (0: none). */
  int record_episodes = 0;
};

/** `pattern` with every "{seed}" replaced by the seed, e.g. models/hybrid_sac_s{seed}.policy. */
std::string SeedCheckpoint(const std::string& pattern, int64_t seed);

/**
 * Loads a bench config; a method with `start:` or `goal:` has its mission checked against the
 * scenario (Scenario::WithMission: inside the bounds, above min_altitude, clear of obstacles).
 * @throws geometry::ConfigError naming the file, key and value
 *   ("bench.yaml: methods[1].goal: below min_altitude (0.5 m), got [50, 50, 0.2]").
 */
BenchConfig LoadBenchConfig(const std::string& path);

/** What RunBenchmark produced. */
struct BenchResult {
  /** summary.json's content: {episodes, seed, reference_path_length, methods, skipped}. */
  nlohmann::ordered_json summary;
  /** The Markdown table of summary.md. */
  std::string table;
};

/**
 * Runs every method on episodes seed .. seed + episodes - 1 of the scenario and writes
 * `<out>/summary.json`, `<out>/summary.md` and `<out>/episodes.csv` (one row per method and
 * episode), and with config.record_episodes > 0 `<out>/recordings/bench.json` (every method on
 * the same first episodes, so the viewer can overlay them).
 * A method whose checkpoint file does not exist is skipped and listed under "skipped" with the
 * reason (a corrupt one is an error). Files are written to temporaries and renamed.
 * @throws geometry::ConfigError / policy::CheckpointError for bad input.
 */
BenchResult RunBenchmark(
    const BenchConfig& config, const std::string& out_dir, int threads,
    const std::function<void(const std::string& method, int done, int total)>& progress = {});

/**
 * The Markdown results table of a summary.json object (the README's table). A method evaluated
 * over several seeds shows its success, collision and timeout rates as "mean [low, high]", the
 * 95 % bootstrap interval across seeds.
 */
std::string ResultsTable(const nlohmann::ordered_json& summary);

}  // namespace uavnav::experiments

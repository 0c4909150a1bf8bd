#pragma once
/**
 * @file
 * The benchmark in shards (DESIGN §11): `bench --shard K/N --out DIR_K` runs every method
 * on its share of the episodes; `merge --bench DIR_0 ... --out DIR` writes the summary.json,
 * summary.md and episodes.csv of the unsharded bench (timing aside). The unsharded bench is the
 * one-shard case of the same code (RunBenchmark = RunBenchShard({0, 1}) + WriteBenchResults).
 */

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/shard.h"

namespace uavnav::experiments {

/** One evaluation of a bench shard: a method, or one training seed of a method. */
struct BenchRun {
  /** The method's row name. */
  std::string method;
  /** The training seed of this checkpoint, or -1 (a method without `seeds`). */
  int64_t training_seed = -1;
  /** The checkpoint file (empty for baselines). */
  std::string checkpoint;
  /// @{
  /** The env's profile and observation type (after the checkpoint's metadata). */
  std::string profile, observation;
  /// @}
  /** Episodes, supervisor counts and timing of this run's share; eval.fingerprint is its own. */
  EvalShard eval;
};

/**
 * What a bench shard (or, merged, the whole bench) produced. Its header's fingerprint holds the
 * scenario's hash and every run's fingerprint, in config order, and the skipped methods; its
 * total_episodes are per method (per seed).
 */
struct BenchShard : ShardHeader {
  /** The scenario's name. */
  std::string scenario_name;
  /** Reference path length, metres (<= 0: unsolved). */
  double reference_path_length_m = 0.0;
  /** The reference path's waypoints (empty if unsolved; for recordings, not in shard files). */
  planning::Path reference_path;
  /** Every run, in config order (a method's seeds in the order listed). */
  std::vector<BenchRun> runs;
  /** Methods left out: name → reason (a missing checkpoint). */
  nlohmann::ordered_json skipped = nlohmann::ordered_json::object();
};

/**
 * Runs share `shard` of the episodes for every method of `config` (each seed of a method with
 * `seeds`); a whole run ({0, 1}) also records config.record_episodes episodes per run. A method
 * with a missing checkpoint (any of its seeds) is skipped with the reason.
 * @throws geometry::ConfigError / policy::CheckpointError for bad input.
 */
BenchShard RunBenchShard(
    const BenchConfig& config, const ShardSpec& shard, int threads,
    const std::function<void(const std::string& method, int done, int total)>& progress = {});

/**
 * The fingerprint RunBenchShard would give the shards of `config` (loads the checkpoints and
 * plans the reference path, runs no episode): a finished shard with it need not run again.
 */
nlohmann::ordered_json BenchFingerprint(const BenchConfig& config);

/** Writes `<dir>/shard.json` (atomically). @throws geometry::ConfigError when it cannot. */
void WriteBenchShard(const BenchShard& shard, const std::string& dir);

/** Reads `<dir>/shard.json`. @throws geometry::ConfigError naming the file, key and value. */
BenchShard ReadBenchShard(const std::string& dir);

/**
 * Merges a complete set of bench shards (any order) into the whole bench.
 * @throws geometry::ConfigError naming the shard (dirs[i] for shards[i]) when the fingerprints
 * differ, a shard appears twice, or one is missing.
 */
BenchShard MergeBenchShards(const std::vector<BenchShard>& shards,
                            const std::vector<std::string>& dirs);

/**
 * The summary of a whole bench: summary.json's object (DESIGN §7, with `seeds`,
 * `*_rate_ci95` and, from 5 seeds, `*_rate_iqm` for methods with seeds), its Markdown table and
 * the episodes CSV (rows of a seed's run named "<method>@seed<k>"); written to
 * `<out_dir>/summary.json`, summary.md and episodes.csv atomically.
 * @throws geometry::ConfigError when the folder cannot be created or written.
 */
BenchResult WriteBenchResults(const BenchShard& whole, const std::string& out_dir);

/** The name of a run's rows in episodes.csv: the method, or "<method>@seed<k>". */
std::string RunRowName(const BenchRun& run);

}  // namespace uavnav::experiments

#pragma once
/**
 * @file
 * Sharded evaluation (DESIGN §11): a share of the episodes run anywhere, merged later into
 * exactly what one unsharded run gives.
 *
 * Shard K of N runs the episodes [floor(K·E/N), floor((K+1)·E/N)) of E. A shard file holds its
 * per-episode rows (every EpisodeInfo field and the episode's difficulty, numbers that
 * round-trip), its supervisor counts,
 * its timing, and a fingerprint of everything that determines the episodes: the scenario file's
 * SHA-256, every EnvConfig field (FieldValues), the controller name or the checkpoint's SHA-256,
 * whether and how the supervisor runs, the seed, the episode count and the reference path length
 * (or that each layout has its own).
 * Merging checks that every shard has the same fingerprint and that 0 .. N−1 are each there once,
 * then concatenates the rows in episode order and recomputes the metrics with ComputeMetrics, as
 * Evaluate does for one run; only timing (ms_per_step) can differ from the unsharded run.
 */

#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uavnav/experiments/evaluation.h"

namespace uavnav::experiments {

/** SHA-256 of `bytes`, as 64 lowercase hex digits (OpenSSL). */
std::string Sha256Hex(const std::string& bytes);

/** SHA-256 of a file's content. @throws geometry::ConfigError naming the file when unreadable. */
std::string FileSha256(const std::string& path);

/** Which share of the episodes to run: shard `index` of `count` (0-based). */
struct ShardSpec {
  /** This shard, 0 .. count − 1. */
  int index = 0;
  /** Number of shards, >= 1. */
  int count = 1;

  /** First episode index of this shard among `total` episodes: floor(index · total / count). */
  int begin(int total) const;
  /** One past its last episode index: floor((index + 1) · total / count). */
  int end(int total) const;
  /** "K/N". */
  std::string ToString() const;
};

/**
 * Parses "K/N" with 0 <= K < N, N >= 1.
 * @throws geometry::ConfigError("command line", flag, ...) quoting the text otherwise.
 */
ShardSpec ParseShardSpec(const std::string& flag, const std::string& text);

/** One episode as JSON (every EpisodeInfo field; ±inf and NaN as the strings "inf", "-inf", "nan").
 */
nlohmann::ordered_json EpisodeToJson(const hybrid::EpisodeInfo& episode);
/** The inverse of EpisodeToJson. @throws geometry::ConfigError naming `source` and `key`. */
hybrid::EpisodeInfo EpisodeFromJson(const nlohmann::ordered_json& json, const std::string& source,
                                    const std::string& key);

/**
 * An episode's difficulty as JSON (every field; NaN and ±inf as in EpisodeToJson), stored
 * beside its row in a shard file.
 */
nlohmann::ordered_json DifficultyToJson(const geometry::EpisodeDifficulty& difficulty);
/** The inverse of DifficultyToJson. @throws geometry::ConfigError naming `source` and `key`. */
geometry::EpisodeDifficulty DifficultyFromJson(const nlohmann::ordered_json& json,
                                               const std::string& source, const std::string& key);

/** Every SupervisorStats field as JSON (the inverse of SupervisorStatsFromJson). */
nlohmann::ordered_json SupervisorStatsToJson(const hybrid::SupervisorStats& stats);
/** The inverse of SupervisorStatsToJson. @throws geometry::ConfigError naming `source` and `key`.
 */
hybrid::SupervisorStats SupervisorStatsFromJson(const nlohmann::ordered_json& json,
                                                const std::string& source, const std::string& key);

/**
 * The first difference between two fingerprints as "key: A vs B" (keys joined with '.'), or
 * "" when they are equal.
 */
std::string FingerprintDifference(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b);

/**
 * What every shard file (an eval's, a bench's) starts with: its share, the whole run's episode
 * count and seed, and the fingerprint the shards of one set share.
 */
struct ShardHeader {
  /** What determines the episodes (see the file comment); equal for all shards of a set. */
  nlohmann::ordered_json fingerprint;
  /** Which share this is ({0, 1} for a whole run). */
  ShardSpec shard;
  /** Episodes of the whole run (all shards). */
  int total_episodes = 0;
  /** Seed of the whole run's episode 0. */
  uint64_t seed = 0;
};

/** What one `uavnav eval` run (or one shard of it) produced, with what determines it. */
struct EvalShard : ShardHeader {
  /** The method's row name, e.g. "hybrid/sac+supervisor". */
  std::string method;
  /** The scenario's name. */
  std::string scenario_name;
  /** Whether the supervisor flew along. */
  bool supervisor = false;
  /** Reference path length, metres (<= 0: not computed). */
  double reference_path_length_m = 0.0;
  /** Each layout's own reference (a generator scenario; EpisodeInfo::reference_path_length_m). */
  bool reference_per_layout = false;
  /** This shard's episodes, in episode order. */
  std::vector<hybrid::EpisodeInfo> episodes;
  /** Their difficulty (EvaluationResult::difficulty), parallel to `episodes`. */
  std::vector<geometry::EpisodeDifficulty> difficulty;
  /** Supervisor counts over this shard's episodes. */
  hybrid::SupervisorStats supervisor_stats;
  /** Wall time of the episodes on one core, seconds (timing; never compared). */
  double seconds = 0.0;
  /** Episodes recorded step by step (config.record_episodes of a whole run); not in shard files. */
  std::vector<EpisodeRecording> recordings;
};

/**
 * Adds a mission given beside the scenario file (`--start/--goal`, a bench method's `start:` /
 * `goal:`) to an evaluation's fingerprint as "mission": {"start", "goal"} (null for an end not
 * given): shards of another mission of the same file are another evaluation. Nothing is added
 * when neither is given.
 */
void AddMissionFingerprint(const std::optional<Eigen::Vector3d>& start,
                           const std::optional<Eigen::Vector3d>& goal,
                           nlohmann::ordered_json* fingerprint);

/**
 * The fingerprint of an evaluation. `controller` or `checkpoint` (exactly one non-empty; the
 * checkpoint is hashed), `env` after the checkpoint's metadata was applied, `config` gives the
 * episodes, seed and supervisor settings (its thread count is left out: results do not depend
 * on it). @throws geometry::ConfigError when a file cannot be read.
 */
nlohmann::ordered_json EvalFingerprint(const std::string& scenario_path,
                                       const hybrid::EnvConfig& env, const std::string& controller,
                                       const std::string& checkpoint,
                                       const EvaluationConfig& config);

/**
 * Runs the episodes of `shard` (of config.episodes from config.seed) with Evaluate and returns
 * them with the fingerprint. config.reference_path_length_m should already be set.
 */
EvalShard EvaluateShard(std::shared_ptr<const geometry::Scenario> scenario,
                        const hybrid::EnvConfig& env_config, const hybrid::Controller& controller,
                        const EvaluationConfig& config, const ShardSpec& shard,
                        nlohmann::ordered_json fingerprint, const std::string& method,
                        const ProgressCallback& progress = {});

/** A shard as the JSON object of its file. */
nlohmann::ordered_json EvalShardToJson(const EvalShard& shard);
/**
 * The inverse of EvalShardToJson; checks the row count and seeds against the shard's range.
 * @throws geometry::ConfigError naming `source` and the key (under `prefix`).
 */
EvalShard EvalShardFromJson(const nlohmann::ordered_json& json, const std::string& source,
                            const std::string& prefix);

/** A JSON file's content. @throws geometry::ConfigError naming the file (`what` it should be). */
nlohmann::ordered_json ReadJsonFile(const std::string& path, const std::string& what);

/**
 * Checks that `specs` (with their fingerprints, from files `paths`) form one complete set:
 * the same count N, equal fingerprints, each of 0 .. N−1 exactly once. Returns, for k = 0 .. N−1,
 * the position of shard k in `specs`.
 * @throws geometry::ConfigError naming the offending file and the first differing key.
 */
std::vector<int> CompleteShardSet(const std::vector<ShardSpec>& specs,
                                  const std::vector<const nlohmann::ordered_json*>& fingerprints,
                                  const std::vector<std::string>& paths);

/** Writes a shard file (JSON), atomically. @throws geometry::ConfigError when it cannot. */
void WriteEvalShard(const EvalShard& shard, const std::string& path);

/** Reads a shard file. @throws geometry::ConfigError naming the file, key and value. */
EvalShard ReadEvalShard(const std::string& path);

/**
 * Merges a complete set of shards (any order) into the whole run: {0, 1}, every episode in
 * order, supervisor counts summed.
 * @throws geometry::ConfigError naming the shard file (paths[i] for shards[i]) when the
 * fingerprints differ, a shard appears twice, or one is missing.
 */
EvalShard MergeEvalShards(const std::vector<EvalShard>& shards,
                          const std::vector<std::string>& paths);

/** The EvaluationResult of a (whole or merged) run: metrics as Evaluate computes them. */
EvaluationResult ToEvaluationResult(const EvalShard& run);

}  // namespace uavnav::experiments

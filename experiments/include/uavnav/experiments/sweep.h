#pragma once
/**
 * @file
 * Seed sweeps (DESIGN §11): training configs × seeds, then the benchmark of their models in
 * shards and a merge, as Slurm job arrays or on this machine.
 *
 * The tasks, in dependency order:
 * @verbatim
   train:i  for i = c · S + s: training config c with seed s → <out>/train/<config stem>/seed_<s>
   eval:k   for k < shards: bench shard k of every trained config (all seeds)
            → <out>/eval/shard_<k>
   merge    the shards → <out>/bench/{summary.json, summary.md, episodes.csv}
   @endverbatim
 * Every task is idempotent and resumable: a training task whose model exists is skipped, one
 * with a checkpoint continues with Train(resume) (so a preempted or requeued task goes on), an
 * evaluation shard whose shard.json has the fingerprint of the current models is skipped.
 */

#include <cstdint>
#include <string>
#include <vector>

#include "uavnav/experiments/benchmark.h"

namespace uavnav::experiments {

/** The Slurm resources of one kind of task (the `slurm.train|eval|merge` sections). */
struct SlurmResources {
  /** --cpus-per-task; also the task's thread count. */
  int cpus_per_task = 1;
  /** --time (Slurm's format, e.g. "02:00:00"). */
  std::string time = "01:00:00";
  /** --mem (e.g. "4G"); empty: the cluster's default. */
  std::string mem;
  /** --partition; empty: the cluster's default. */
  std::string partition;
  /** The array's %M: at most this many tasks at once (0: no limit). */
  int max_parallel = 0;
  /** Extra `#SBATCH` lines, verbatim (e.g. "--account=nav"). */
  std::vector<std::string> options;
};

/**
 * A sweep file (`configs/sweeps/<name>.yaml`). Relative paths resolve against the file's folder.
 */
struct SweepConfig {
  /** Prefix of the Slurm job names. */
  std::string name = "uavnav-sweep";
  /** Training configs (`configs/train/<name>.yaml`); their file stems name the methods. */
  std::vector<std::string> train_configs;
  /** Training seeds (each config is trained once per seed, `train --seed`). */
  std::vector<int64_t> seeds;
  /** The file of each run the evaluation uses: model.ckpt or best_model.ckpt. */
  std::string model = "model.ckpt";
  /** Evaluation scenario. */
  std::string scenario;
  /** Evaluation episodes per seed. */
  int episodes = 2000;
  /** Seed of evaluation episode 0 (test episodes start at 1000000). */
  uint64_t seed = 1000000;
  /** Evaluation shards (the eval array's size). */
  int shards = 1;
  /** Env config of the evaluation; empty: each training config's own env. */
  std::string env;
  /** Supervisor config; empty: the built-in defaults. */
  std::string supervisor_config;
  /** Also evaluate every config wrapped in the supervisor ("<stem>+supervisor"). */
  bool with_supervisor = false;
  /// @{
  /** Slurm resources per kind of task: training, evaluation, merge. */
  SlurmResources train_resources, eval_resources, merge_resources;
  /// @}
};

/**
 * Loads a sweep file (schema in configs/sweeps/README.md).
 * @throws geometry::ConfigError naming the file, the key and the bad value.
 */
SweepConfig LoadSweepConfig(const std::string& path);

/** One task of a sweep. */
struct SweepTask {
  /** A training run, an evaluation shard, or the merge of the shards. */
  enum class Kind { kTrain, kEval, kMerge };
  /** Which of them this task is. */
  Kind kind = Kind::kTrain;
  /** Index within its kind (the Slurm array index); 0 for the merge. */
  int index = 0;
  /** Training: the config file and seed. */
  std::string train_config;
  /** Training: the seed (`train --seed`). */
  int64_t train_seed = 0;
  /** Its output folder. */
  std::string out_dir;
  /** "train:3", "eval:1", "merge". */
  std::string id() const;
};

/** Every task of the sweep with outputs under `out_dir`, in dependency order. */
std::vector<SweepTask> PlanSweep(const SweepConfig& config, const std::string& out_dir);

/** The bench the evaluation tasks run: one method per training config (and +supervisor), all seeds.
 */
BenchConfig SweepBenchConfig(const SweepConfig& config, const std::string& out_dir);

/** "done", "partial (checkpoint at episode N)" or "to do": what running the task would do. */
std::string TaskStatus(const SweepConfig& config, const std::string& out_dir,
                       const SweepTask& task);

/**
 * Finds task `id` ("train:3", "eval:1", "merge") of the plan.
 * @throws geometry::ConfigError("command line", "--run-task", ...) for an unknown id.
 */
SweepTask FindTask(const std::vector<SweepTask>& plan, const std::string& id);

/**
 * Runs one task, idempotently (see the file comment); progress lines go to stderr.
 * @param config the sweep.
 * @param out_dir the sweep's output folder (as given to PlanSweep).
 * @param task one task of PlanSweep(config, out_dir).
 * @param threads evaluation worker threads.
 * @throws whatever Train, RunBenchShard or the merge throw.
 */
void RunSweepTask(const SweepConfig& config, const std::string& out_dir, const SweepTask& task,
                  int threads);

/**
 * Writes `<out>/slurm/{train,eval,merge}.sbatch` (job arrays `#SBATCH --array=0-N%M` with the
 * sweep's resources, each task running `<uavnav> sweep --config <config_path> --out <out>
 * --run-task ...`) and `<out>/slurm/submit.sh`, and returns the one-line command that submits all
 * three (evaluation after training, merge after evaluation: --dependency=afterok).
 * @throws geometry::ConfigError when the files cannot be written.
 */
std::string WriteSlurmScripts(const SweepConfig& config, const std::string& config_path,
                              const std::string& out_dir, const std::string& uavnav_binary);

/**
 * Runs every task here, `jobs` at a time, each as a child process `<uavnav> sweep ... --run-task
 * ID` with its output in `<out>/logs/<id>.log`; waits for each stage before the next.
 * @throws std::runtime_error naming the task and its log when one fails.
 */
void RunSweepLocally(const SweepConfig& config, const std::string& config_path,
                     const std::string& out_dir, int jobs, const std::string& uavnav_binary);

}  // namespace uavnav::experiments

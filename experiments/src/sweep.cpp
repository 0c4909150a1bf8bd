#include "uavnav/experiments/sweep.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "uavnav/core/atomic_file.h"
#include "uavnav/experiments/bench_shard.h"
#include "uavnav/experiments/training.h"
#include "uavnav/geometry/config_error.h"

extern char** environ;

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using geometry::ConfigError;

std::string Stem(const std::string& path) { return fs::path(path).stem().string(); }

std::string TrainDir(const std::string& out_dir, const std::string& config, int64_t seed) {
  return (fs::path(out_dir) / "train" / Stem(config) / ("seed_" + std::to_string(seed))).string();
}

std::string ShardDir(const std::string& out_dir, int k) {
  return (fs::path(out_dir) / "eval" / ("shard_" + std::to_string(k))).string();
}

std::string BenchDir(const std::string& out_dir) { return (fs::path(out_dir) / "bench").string(); }

// Whether shard_<k>/shard.json exists and was made from the current models.
bool ShardIsCurrent(const std::string& dir, const nlohmann::ordered_json& fingerprint) {
  if (!fs::exists(fs::path(dir) / "shard.json")) return false;
  try {
    return ReadBenchShard(dir).fingerprint == fingerprint;
  } catch (const std::invalid_argument&) {
    return false;  // unreadable: run it again
  }
}

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void WriteScript(const std::string& path, const std::string& text) {
  core::WriteFileAtomically(path, text);
  fs::permissions(path, fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                  fs::perm_options::add);
}

std::string SbatchScript(const SweepConfig& config, const SlurmResources& r,
                         const std::string& kind, int array_size, const std::string& command,
                         const std::string& log_dir) {
  std::string s = "#!/bin/bash\n";
  s += "# Written by `uavnav sweep --slurm`: the " + kind + " tasks of sweep '" + config.name +
       "'.\n";
  s += "#SBATCH --job-name=" + config.name + "-" + kind + "\n";
  if (array_size > 0) {
    s += "#SBATCH --array=0-" + std::to_string(array_size - 1) +
         (r.max_parallel > 0 ? "%" + std::to_string(r.max_parallel) : "") + "\n";
  }
  s += "#SBATCH --cpus-per-task=" + std::to_string(r.cpus_per_task) + "\n";
  s += "#SBATCH --time=" + r.time + "\n";
  if (!r.mem.empty()) s += "#SBATCH --mem=" + r.mem + "\n";
  if (!r.partition.empty()) s += "#SBATCH --partition=" + r.partition + "\n";
  s += "#SBATCH --output=" + log_dir + "/" + kind + (array_size > 0 ? "_%a" : "") + ".log\n";
  s += "#SBATCH --open-mode=append\n#SBATCH --requeue\n";
  for (const std::string& option : r.options) s += "#SBATCH " + option + "\n";
  s += "set -euo pipefail\n";
  s += "# Idempotent: a finished task is skipped, a preempted training run resumes.\n";
  s += "exec " + command + "\n";
  return s;
}

// The task's log in <out>/logs, named as the Slurm scripts name them: train_3.log, merge.log.
std::string LogName(const SweepTask& t) {
  return t.kind == SweepTask::Kind::kMerge
             ? "merge.log"
             : (t.kind == SweepTask::Kind::kTrain ? "train_" : "eval_") + std::to_string(t.index) +
                   ".log";
}

}  // namespace

std::string SweepTask::id() const {
  switch (kind) {
    case Kind::kTrain:
      return "train:" + std::to_string(index);
    case Kind::kEval:
      return "eval:" + std::to_string(index);
    case Kind::kMerge:
      return "merge";
  }
  return "?";
}

std::vector<SweepTask> PlanSweep(const SweepConfig& config, const std::string& out_dir) {
  std::vector<SweepTask> plan;
  int index = 0;
  for (const std::string& file : config.train_configs) {
    for (int64_t seed : config.seeds) {
      SweepTask t;
      t.kind = SweepTask::Kind::kTrain;
      t.index = index++;
      t.train_config = file;
      t.train_seed = seed;
      t.out_dir = TrainDir(out_dir, file, seed);
      plan.push_back(t);
    }
  }
  for (int k = 0; k < config.shards; ++k) {
    SweepTask t;
    t.kind = SweepTask::Kind::kEval;
    t.index = k;
    t.out_dir = ShardDir(out_dir, k);
    plan.push_back(t);
  }
  SweepTask merge;
  merge.kind = SweepTask::Kind::kMerge;
  merge.out_dir = BenchDir(out_dir);
  plan.push_back(merge);
  return plan;
}

BenchConfig SweepBenchConfig(const SweepConfig& config, const std::string& out_dir) {
  BenchConfig bench;
  bench.scenario = config.scenario;
  bench.episodes = config.episodes;
  bench.seed = config.seed;
  bench.supervisor_config = config.supervisor_config;
  for (const std::string& file : config.train_configs) {
    BenchMethod m;
    m.name = Stem(file);
    m.checkpoint =
        (fs::path(out_dir) / "train" / Stem(file) / "seed_{seed}" / config.model).string();
    m.seeds = config.seeds;
    m.env = config.env.empty() ? LoadTrainingConfig(file).env : config.env;
    bench.methods.push_back(m);
    if (config.with_supervisor) {
      m.name += "+supervisor";
      m.supervisor = true;
      bench.methods.push_back(m);
    }
  }
  return bench;
}

std::string TaskStatus(const SweepConfig& config, const std::string& out_dir,
                       const SweepTask& task) {
  switch (task.kind) {
    case SweepTask::Kind::kTrain: {
      const TrainingOutputs files = TrainingOutputs::In(task.out_dir);
      if (fs::exists(files.final_model)) return "done";
      if (fs::exists(files.checkpoint)) return "partial (resumes from " + files.checkpoint + ")";
      return "to do";
    }
    case SweepTask::Kind::kEval: {
      if (!fs::exists(fs::path(task.out_dir) / "shard.json")) return "to do";
      for (const SweepTask& t : PlanSweep(config, out_dir)) {
        if (t.kind == SweepTask::Kind::kTrain &&
            !fs::exists(TrainingOutputs::In(t.out_dir).final_model)) {
          return "to do (after training)";
        }
      }
      return ShardIsCurrent(task.out_dir, BenchFingerprint(SweepBenchConfig(config, out_dir)))
                 ? "done"
                 : "to do (older models)";
    }
    case SweepTask::Kind::kMerge:
      return fs::exists(fs::path(task.out_dir) / "summary.json") ? "done (reruns: it is cheap)"
                                                                 : "to do";
  }
  return "?";
}

SweepTask FindTask(const std::vector<SweepTask>& plan, const std::string& id) {
  int trains = 0, evals = 0;
  for (const SweepTask& t : plan) {
    if (t.id() == id) return t;
    trains += t.kind == SweepTask::Kind::kTrain;
    evals += t.kind == SweepTask::Kind::kEval;
  }
  throw ConfigError("command line", "--run-task",
                    "no task '" + id + "' in this sweep (expected train:0.." +
                        std::to_string(trains - 1) + ", eval:0.." + std::to_string(evals - 1) +
                        " or merge)");
}

void RunSweepTask(const SweepConfig& config, const std::string& out_dir, const SweepTask& task,
                  int threads) {
  switch (task.kind) {
    case SweepTask::Kind::kTrain: {
      const TrainingOutputs files = TrainingOutputs::In(task.out_dir);
      if (fs::exists(files.final_model)) {
        std::fprintf(stderr, "sweep: %s done already (%s)\n", task.id().c_str(),
                     files.final_model.c_str());
        return;
      }
      const bool resume = fs::exists(files.checkpoint);
      if (!resume) {
        // Stopped before its first checkpoint: nothing to resume, start again.
        for (const std::string& f : {files.log_csv, files.validation_csv, files.best_model})
          fs::remove(f);
      }
      std::fprintf(stderr, "sweep: %s: %s seed %lld -> %s%s\n", task.id().c_str(),
                   task.train_config.c_str(), static_cast<long long>(task.train_seed),
                   task.out_dir.c_str(), resume ? " (resuming)" : "");
      const TrainingConfig training = LoadTrainingConfig(task.train_config);
      const int64_t every = std::max<int64_t>(1, training.episodes / 10);
      Train(training, task.out_dir, task.train_seed, resume, [&](const TrainingProgress& p) {
        const int64_t done = p.stats.episode + 1;
        if (done % every == 0 || done == p.total_episodes) {
          std::fprintf(stderr, "sweep: %s: episode %lld/%lld, success50 %.0f %%\n",
                       task.id().c_str(), static_cast<long long>(done),
                       static_cast<long long>(p.total_episodes), 100 * p.success_rate_50);
        }
      });
      return;
    }
    case SweepTask::Kind::kEval: {
      const BenchConfig bench = SweepBenchConfig(config, out_dir);
      // The fingerprint costs a reference plan: only worth it when a shard is there to compare.
      if (fs::exists(fs::path(task.out_dir) / "shard.json") &&
          ShardIsCurrent(task.out_dir, BenchFingerprint(bench))) {
        std::fprintf(stderr, "sweep: %s done already (%s/shard.json)\n", task.id().c_str(),
                     task.out_dir.c_str());
        return;
      }
      const BenchShard shard = RunBenchShard(bench, ShardSpec{task.index, config.shards}, threads);
      if (!shard.skipped.empty()) {
        throw ConfigError(
            task.id(), "",
            "models missing: " + shard.skipped.dump() + " (run the training tasks first)");
      }
      WriteBenchShard(shard, task.out_dir);
      std::fprintf(stderr, "sweep: %s wrote %s/shard.json\n", task.id().c_str(),
                   task.out_dir.c_str());
      return;
    }
    case SweepTask::Kind::kMerge: {
      std::vector<BenchShard> shards;
      std::vector<std::string> dirs;
      for (int k = 0; k < config.shards; ++k) {
        dirs.push_back(ShardDir(out_dir, k));
        shards.push_back(ReadBenchShard(dirs.back()));
      }
      const BenchResult result = WriteBenchResults(MergeBenchShards(shards, dirs), task.out_dir);
      std::fprintf(stderr, "sweep: merge wrote %s/summary.json\n", task.out_dir.c_str());
      std::printf("%s", result.table.c_str());
      return;
    }
  }
}

std::string WriteSlurmScripts(const SweepConfig& config, const std::string& config_path,
                              const std::string& out_dir, const std::string& uavnav_binary) {
  const std::string out = fs::absolute(out_dir).lexically_normal().string();
  const std::string slurm = out + "/slurm", logs = out + "/logs";
  std::error_code ec;
  fs::create_directories(slurm, ec);
  fs::create_directories(logs, ec);
  if (ec)
    throw ConfigError("command line", "--out", "cannot create '" + slurm + "': " + ec.message());
  const std::string base = ShellQuote(fs::absolute(uavnav_binary).string()) + " sweep --config " +
                           ShellQuote(fs::absolute(config_path).lexically_normal().string()) +
                           " --out " + ShellQuote(out);
  const int trains = static_cast<int>(config.train_configs.size() * config.seeds.size());
  WriteScript(slurm + "/train.sbatch",
              SbatchScript(config, config.train_resources, "train", trains,
                           base + " --run-task \"train:$SLURM_ARRAY_TASK_ID\"", logs));
  WriteScript(
      slurm + "/eval.sbatch",
      SbatchScript(
          config, config.eval_resources, "eval", config.shards,
          base +
              " --run-task \"eval:$SLURM_ARRAY_TASK_ID\" --threads \"${SLURM_CPUS_PER_TASK:-1}\"",
          logs));
  WriteScript(slurm + "/merge.sbatch", SbatchScript(config, config.merge_resources, "merge", 0,
                                                    base + " --run-task merge", logs));
  const std::string line = "t=$(sbatch --parsable " + ShellQuote(slurm + "/train.sbatch") +
                           ") && e=$(sbatch --parsable --dependency=afterok:${t%%;*} " +
                           ShellQuote(slurm + "/eval.sbatch") +
                           ") && m=$(sbatch --parsable --dependency=afterok:${e%%;*} " +
                           ShellQuote(slurm + "/merge.sbatch") + ") && echo \"$t $e $m\"";
  WriteScript(slurm + "/submit.sh",
              "#!/bin/bash\n# Written by `uavnav sweep --slurm`: submits training, evaluation "
              "(after training) and merge (after evaluation); prints the three job ids.\n"
              "set -euo pipefail\n" +
                  line + "\n");
  return line;
}

void RunSweepLocally(const SweepConfig& config, const std::string& config_path,
                     const std::string& out_dir, int jobs, const std::string& uavnav_binary) {
  if (jobs < 1)
    throw ConfigError("command line", "--local", "must be >= 1, got " + std::to_string(jobs));
  const std::string logs = (fs::path(out_dir) / "logs").string();
  std::error_code ec;
  fs::create_directories(logs, ec);
  if (ec)
    throw ConfigError("command line", "--out", "cannot create '" + logs + "': " + ec.message());
  const int cores = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  const int threads = std::max(1, cores / jobs);
  const std::vector<SweepTask> plan = PlanSweep(config, out_dir);
  // One stage at a time (training, evaluation, merge), `jobs` tasks of it at once.
  for (SweepTask::Kind kind :
       {SweepTask::Kind::kTrain, SweepTask::Kind::kEval, SweepTask::Kind::kMerge}) {
    std::vector<SweepTask> stage;
    for (const SweepTask& t : plan) {
      if (t.kind == kind) stage.push_back(t);
    }
    std::map<pid_t, SweepTask> running;
    std::string failure;
    size_t next = 0;
    while (next < stage.size() || !running.empty()) {
      while (failure.empty() && next < stage.size() && static_cast<int>(running.size()) < jobs) {
        const SweepTask& t = stage[next++];
        const std::string log = logs + "/" + LogName(t);
        std::vector<std::string> args = {
            uavnav_binary, "sweep",      "--config", config_path, "--out",
            out_dir,       "--run-task", t.id(),     "--threads", std::to_string(threads)};
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                         O_WRONLY | O_CREAT | O_APPEND, 0644);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
        pid_t pid = 0;
        const int error =
            posix_spawn(&pid, uavnav_binary.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (error != 0)
          throw std::runtime_error("sweep: cannot start " + uavnav_binary + ": " +
                                   std::strerror(error));
        std::fprintf(stderr, "sweep: started %s (log %s)\n", t.id().c_str(), log.c_str());
        running[pid] = t;
      }
      if (running.empty()) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error(std::string("sweep: waitpid: ") + std::strerror(errno));
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      std::fprintf(stderr, "sweep: %s %s\n", it->second.id().c_str(), ok ? "finished" : "FAILED");
      if (!ok && failure.empty()) {
        failure = "sweep: task " + it->second.id() + " failed (see " + logs + "/" +
                  LogName(it->second) + ")";
      }
      running.erase(it);
    }
    if (!failure.empty()) throw std::runtime_error(failure);
  }
}

}  // namespace uavnav::experiments

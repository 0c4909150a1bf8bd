#include <unistd.h>

#include <climits>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "commands.h"
#include "uavnav/experiments/sweep.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::apps {
namespace {

// This executable's path, for the tasks the sweep starts (locally or from Slurm scripts).
std::string SelfPath(const char* fallback) {
  char buffer[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof(buffer) - 1);
  if (n <= 0) return fallback;
  buffer[n] = '\0';
  return buffer;
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Training configs x seeds and their evaluation: plan, Slurm job arrays, or local");
  cmd->footer(
      "A sweep file (configs/sweeps/*.yaml, schema in configs/sweeps/README.md) lists training\n"
      "configs, seeds and the evaluation of their models. The tasks: train:i (config x seed, into\n"
      "<out>/train/<config>/seed_<s>), eval:k (bench shard k of every trained model, all seeds,\n"
      "into <out>/eval/shard_<k>), merge (into <out>/bench: summary.json with per-seed rates and\n"
      "bootstrap intervals, summary.md, episodes.csv). Every task is idempotent: a finished one\n"
      "is skipped, a training run with a checkpoint resumes (so requeued Slurm tasks continue).\n"
      "  --plan      print the tasks and their state\n"
      "  --slurm     write <out>/slurm/{train,eval,merge}.sbatch and submit.sh; print the one-line\n"
      "              sbatch command that submits all three (afterok dependencies)\n"
      "  --local J   run every task here, J at a time (logs in <out>/logs)\n"
      "  --run-task ID  run one task (what the Slurm scripts call)");
  struct Args {
    std::string config, out, run_task;
    bool plan = false, slurm = false;
    int local = 0;
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--config", a->config, "Sweep file (configs/sweeps/*.yaml)")->required();
  cmd->add_option("--out", a->out, "Output folder of the whole sweep")->required();
  auto* plan = cmd->add_flag("--plan", a->plan, "Print the task list with each task's state");
  auto* slurm = cmd->add_flag("--slurm", a->slurm, "Write the Slurm scripts and print the submit command");
  auto* local = cmd->add_option("--local", a->local, "Run all tasks on this machine, J at a time");
  auto* run_task = cmd->add_option("--run-task", a->run_task, "Run one task: train:I, eval:K or merge");
  cmd->add_option("--threads", a->threads, "Evaluation threads of --run-task eval:K")->capture_default_str();
  plan->excludes(slurm)->excludes(local)->excludes(run_task);
  slurm->excludes(local)->excludes(run_task);
  local->excludes(run_task);
  cmd->callback([a] {
    const experiments::SweepConfig config = experiments::LoadSweepConfig(a->config);
    const std::vector<experiments::SweepTask> tasks = experiments::PlanSweep(config, a->out);
    if (!a->run_task.empty()) {
      if (a->threads < 1) throw geometry::ConfigError("command line", "--threads", "must be >= 1");
      experiments::RunSweepTask(config, a->out, experiments::FindTask(tasks, a->run_task),
                                a->threads);
      return;
    }
    if (a->slurm) {
      std::printf(
          "%s\n",
          experiments::WriteSlurmScripts(config, a->config, a->out, SelfPath("uavnav")).c_str());
      return;
    }
    if (a->local != 0) {
      if (a->local < 1)
        throw geometry::ConfigError("command line", "--local",
                                    "must be >= 1, got " + std::to_string(a->local));
      experiments::RunSweepLocally(config, a->config, a->out, a->local, SelfPath("uavnav"));
      std::printf("sweep: done; merged bench in %s/bench (summary.json, summary.md, episodes.csv)\n", a->out.c_str());
      return;
    }
    if (!a->plan) {
      throw geometry::ConfigError("command line", "--plan", "give one of --plan, --slurm, --local J, --run-task ID");
    }
    for (const experiments::SweepTask& t : tasks) {
      std::string what;
      if (t.kind == experiments::SweepTask::Kind::kTrain) {
        what = std::filesystem::path(t.train_config).filename().string() + " seed " + std::to_string(t.train_seed);
      } else if (t.kind == experiments::SweepTask::Kind::kEval) {
        what = "bench shard " + std::to_string(t.index) + "/" + std::to_string(config.shards) + ", " +
               std::to_string(config.episodes) + " episodes per model";
      } else {
        what = "merge the " + std::to_string(config.shards) + " shards";
      }
      std::printf("%-9s %-44s -> %s  [%s]\n", t.id().c_str(), what.c_str(), t.out_dir.c_str(),
                  experiments::TaskStatus(config, a->out, t).c_str());
    }
  });
}

}  // namespace uavnav::apps

#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "progress.h"
#include "uavnav/experiments/training.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::apps {

void AddTrainCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("train", "Train SAC, TD3 or DDPG with a CSV log and resumable checkpoints");
  cmd->footer("Train SAC, TD3 or DDPG on the navigation MDP, as the config says (configs/train/paper_*:\n"
      "the paper's protocol; configs/train/hybrid_*: ours, README \"Training\"). Writes\n"
      "<out>/train_log.csv (one row per episode), <out>/checkpoint.ckpt (resumable, every\n"
      "checkpoint_every episodes), <out>/validation.csv and <out>/best_model.ckpt (with\n"
      "validation_episodes > 0) and, at the end, <out>/model.ckpt.");
  struct Args {
    std::string config, out;
    long long seed = -1;
    int threads = 0;
    bool resume = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--config", a->config, "Training config YAML (configs/train/*.yaml)")->required();
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->add_option("--seed", a->seed, "Override the config's trainer.seed (>= 0)");
  cmd->add_option("--threads", a->threads,
                  "Threads per SAC update, 1 or 2 (overrides trainer.update_threads; the same "
                  "seed and count repeat bit for bit, 1 and 2 give different runs)");
  cmd->add_flag("--resume", a->resume, "Continue the run in --out from its last checkpoint");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a] {
    experiments::TrainingConfig config = experiments::LoadTrainingConfig(a->config);
    if (a->threads != 0) {
      if (a->threads != 1 && a->threads != 2) {
        throw geometry::ConfigError("command line", "--threads",
                                    "must be 1 or 2, got " + std::to_string(a->threads));
      }
      config.trainer.update_threads = a->threads;
    }
    // A line that rewrites itself on a terminal, 20 lines in a log file; the time left
    // extrapolates this process's episodes per second (a resumed run starts the clock afresh).
    ProgressPrinter printer("train", a->quiet, 20);
    experiments::Train(
        config, a->out, a->seed, a->resume, [&printer](const experiments::TrainingProgress& p) {
          char stats[160];
          std::snprintf(stats, sizeof(stats), "steps %lld  ma50 %.1f  success50 %.0f %%  eps %.3f",
                        static_cast<long long>(p.stats.env_steps), p.reward_ma50,
                        100 * p.success_rate_50, p.stats.epsilon);
          printer.Report("episode", p.stats.episode + 1, p.total_episodes, stats);
        });
    std::printf("trained %s: %s\n", config.agent.algorithm.c_str(),
                experiments::TrainingOutputs::In(a->out).final_model.c_str());
  });
}

}  // namespace uavnav::apps

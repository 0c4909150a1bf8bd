#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "cli_util.h"
#include "commands.h"
#include "eval_report.h"
#include "progress.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/experiments/evaluation.h"
#include "uavnav/experiments/shard.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::apps {
namespace {

bool ParseOnOff(const std::string& flag, const std::string& text) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw geometry::ConfigError("command line", flag, "expected on or off, got '" + text + "'");
}


}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate a baseline or a checkpoint on seeded episodes (DESIGN §7 metrics)");
  cmd->footer("Evaluate a controller on seeded episodes (episode i uses seed S + i, so every method\n"
      "sees the same episodes) and print the metrics of DESIGN §7.\n"
      "Across machines: run `eval ... --shard K/N --out shard_K.json` for K = 0 .. N-1 (same\n"
      "arguments otherwise), then `uavnav merge shard_*.json [--json] [--episodes-csv F]` prints\n"
      "and writes what the unsharded eval would (timing aside).");
  struct Args {
    std::string controller, checkpoint, scenario = "configs/scenarios/paper_test.yaml";
    std::string env = "configs/env/hybrid.yaml", supervisor = "off", supervisor_config, episodes_csv;
    std::string record, shard, out;
    int record_episodes = 20;
    int episodes = 100, threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    long long seed = 1000000;
    bool json = false, quiet = false, reference = true;
  };
  auto a = std::make_shared<Args>();
  auto* controller = cmd->add_option("--controller", a->controller,
                                     "Baseline: straight, random, potential_field, rrtstar_tracker");
  auto* checkpoint = cmd->add_option("--checkpoint", a->checkpoint,
                                     "A trained agent (uavnav train's model.ckpt); its env settings "
                                     "(profile, observation) apply unless --env is given");
  cmd->add_option("--scenario", a->scenario, "Scenario YAML file")->capture_default_str();
  auto* env_option = cmd->add_option(
      "--env", a->env,
      "Environment config YAML (profile, limits, rewards); with --checkpoint, its recorded "
      "profile, observation and goal_reward apply unless --env is given")->capture_default_str();
  cmd->add_option("--episodes", a->episodes, "Number of episodes")->capture_default_str();
  cmd->add_option("--supervisor", a->supervisor, "Wrap the controller in the safety supervisor: on|off")
      ->capture_default_str();
  cmd->add_option("--supervisor-config", a->supervisor_config,
                  "Supervisor config YAML; default: the built-in values of configs/supervisor.yaml");
  cmd->add_option("--seed", a->seed, "Seed of episode 0 (the test episodes start at 1000000)")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--episodes-csv", a->episodes_csv,
                  "Also write one row per episode (outcome, return, final position, ...) to this CSV");
  cmd->add_option("--record", a->record,
                  "Write the first --record-episodes episodes, step by step, to this recording "
                  "(JSON; show it with uavnav view)");
  auto* record_episodes = cmd->add_option(
      "--record-episodes", a->record_episodes,
      "How many episodes --record keeps (default: all, up to 20)");
  cmd->add_flag("--json", a->json, "Print JSON instead of a table");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_flag("!--no-reference", a->reference,
                "Skip the RRT* reference path (path_length_ratio becomes null); with a layout: "
                "scenario the reference is planned once per layout flown");
  cmd->add_option("--shard", a->shard,
                  "Run only share K/N of the episodes (0 <= K < N) and write it to --out for "
                  "uavnav merge");
  cmd->add_option("--out", a->out,
                  "Write the run (or the shard) as a shard file: per-episode rows and the "
                  "fingerprint of what determines them");
  controller->excludes(checkpoint);
  cmd->callback([a, env_option, record_episodes] {
    if (a->controller.empty() == a->checkpoint.empty()) {
      throw geometry::ConfigError("command line", "--controller",
                                  "give exactly one of --controller and --checkpoint");
    }
    if (a->seed < 0) throw geometry::ConfigError("command line", "--seed", "must be >= 0");
    const experiments::ShardSpec shard = a->shard.empty()
                                             ? experiments::ShardSpec{}
                                             : experiments::ParseShardSpec("--shard", a->shard);
    if (!a->shard.empty() && a->out.empty()) {
      throw geometry::ConfigError("command line", "--shard", "needs --out SHARD.json to write the shard to");
    }
    if (shard.count > 1 && !a->episodes_csv.empty()) {
      throw geometry::ConfigError("command line", "--episodes-csv",
                                  "not with --shard: uavnav merge writes the whole CSV");
    }
    if (shard.count > 1 && !a->record.empty()) {
      throw geometry::ConfigError("command line", "--record", "not with --shard (record an unsharded eval)");
    }
    // Refuse an unwritable output before the evaluation, not after it.
    if (!a->episodes_csv.empty()) RequireOutputFolder("--episodes-csv", a->episodes_csv);
    if (!a->out.empty()) RequireOutputFolder("--out", a->out);
    CheckRecordFlags(a->record, record_episodes->count() > 0, a->record_episodes);
    experiments::EvalRequest request;
    request.controller = a->controller;
    request.checkpoint = a->checkpoint;
    request.scenario = a->scenario;
    request.env = a->env;
    request.env_given = env_option->count() > 0;
    request.supervisor_config = a->supervisor_config;
    request.evaluation.episodes = a->episodes;
    request.evaluation.seed = static_cast<uint64_t>(a->seed);
    request.evaluation.threads = a->threads;
    request.evaluation.supervisor = ParseOnOff("--supervisor", a->supervisor);
    if (!a->record.empty()) request.evaluation.record_episodes = std::min(a->record_episodes, a->episodes);
    request.reference = a->reference;
    request.shard = shard;
    request.out = a->out;
    request.episodes_csv = a->episodes_csv;
    request.record = a->record;
    ProgressPrinter printer("eval", a->quiet, 10);
    const std::string label = a->checkpoint.empty() ? a->controller : a->checkpoint;
    const experiments::EvalRun run =
        experiments::RunEval(request, [&printer, &label](int done, int total) {
          printer.Report(label + " episodes", done, total);
        });
    if (shard.count > 1) {
      std::printf("eval: wrote shard %s (episodes %d..%d of %d) to %s\n", shard.ToString().c_str(),
                  shard.begin(a->episodes), shard.end(a->episodes) - 1, a->episodes, a->out.c_str());
      return;
    }
    PrintEvaluation(run.shard, run.result, a->json);
  });
}

}  // namespace uavnav::apps

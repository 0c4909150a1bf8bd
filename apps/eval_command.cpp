#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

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
  // The flags that are not options as they are: --seed (signed here), --supervisor (on|off).
  struct Args {
    experiments::EvalOptions options;
    std::string supervisor = "off";
    long long seed = static_cast<long long>(experiments::EvalOptions{}.seed);
    std::string start, goal, model;
    bool json = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  experiments::EvalOptions* o = &a->options;
  auto* controller =
      cmd->add_option("--controller", o->controller,
                      "Baseline: straight, random, potential_field, rrtstar_tracker");
  auto* checkpoint =
      cmd->add_option("--checkpoint", o->checkpoint,
                      "A trained agent (uavnav train's model.ckpt); its env settings "
                      "(profile, observation) apply unless --env is given");
  auto* model = cmd->add_option(
      "--model", a->model,
      "A shipped model by name, e.g. navigator_sac: models/NAME.ckpt (or models/NAME with its "
      ".ckpt or .policy extension), from the working folder, else the data folder "
      "(uavnav --help); as --checkpoint otherwise");
  auto* scenario = AddDefaultFileOption(cmd, "--scenario", &o->scenario, "Scenario YAML file");
  cmd->add_option("--start", a->start,
                  "Fly another mission: start x,y,z in metres (replaces the scenario's, or a "
                  "generator's mission before sampling)");
  cmd->add_option("--goal", a->goal, "Fly another mission: goal x,y,z in metres");
  auto* env_option = cmd->add_option(
      "--env", o->env,
      "Environment config YAML (profile, limits, rewards); default: the built-in values of "
      "configs/env/hybrid.yaml (from any folder), with --checkpoint the checkpoint's recorded "
      "env settings (observation, decision interval, action limits) over them");
  cmd->add_option("--disturbances", o->disturbances,
                  "Fly outside the perfect simulator: a disturbances file (e.g. "
                  "configs/disturbances/realistic.yaml; docs/disturbances.md) replacing the "
                  "env's disturbances block")
      ->check(CLI::ExistingFile);
  cmd->add_option("--episodes", o->episodes, "Number of episodes")->capture_default_str();
  cmd->add_option("--supervisor", a->supervisor, "Wrap the controller in the safety supervisor: on|off")
      ->capture_default_str();
  cmd->add_option(
      "--supervisor-config", o->supervisor_config,
      "Supervisor config YAML; default: the built-in values of configs/supervisor.yaml");
  cmd->add_option("--seed", a->seed, "Seed of episode 0 (the test episodes start at 1000000)")
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option(
      "--episodes-csv", o->episodes_csv,
      "Also write one row per episode (outcome, return, final position, ...) to this CSV");
  cmd->add_option("--record", o->record,
                  "Write the first --record-episodes episodes, step by step, to this recording "
                  "(JSON; show it with uavnav view)");
  auto* record_episodes =
      cmd->add_option("--record-episodes", o->record_episodes,
                      "How many episodes --record keeps (default: all, up to 20)");
  cmd->add_flag("--guided", o->guided,
                "Route guidance: the controller flies to a point ahead on an A* lattice route "
                "around the static obstacles, replanned when progress stalls, its velocity "
                "kept 3 m off the static obstacles by a clearance filter "
                "(docs/layouts.md; method navigator_guided/sac for the navigator)");
  cmd->add_flag("--json", a->json, "Print JSON instead of a table");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_flag("!--no-reference", o->reference,
                "Skip the RRT* reference path (path_length_ratio becomes null); with a layout: "
                "scenario the reference is planned once per layout flown");
  cmd->add_option("--shard", o->shard,
                  "Run only share K/N of the episodes (0 <= K < N) and write it to --out for "
                  "uavnav merge");
  cmd->add_option("--out", o->out,
                  "Write the run (or the shard) as a shard file: per-episode rows and the "
                  "fingerprint of what determines them");
  controller->excludes(checkpoint);
  model->excludes(checkpoint);
  model->excludes(controller);
  cmd->callback([a, env_option, record_episodes, scenario, model] {
    if (a->seed < 0) throw geometry::ConfigError("command line", "--seed", "must be >= 0");
    experiments::EvalOptions& options = a->options;
    UseDefaultFile(scenario, &options.scenario);
    if (model->count() > 0) options.checkpoint = FindShippedModel(a->model);
    options.seed = static_cast<uint64_t>(a->seed);
    options.supervisor = ParseOnOff("--supervisor", a->supervisor);
    if (!a->start.empty()) options.start = ParsePoint("--start", a->start);
    if (!a->goal.empty()) options.goal = ParsePoint("--goal", a->goal);
    options.env_given = env_option->count() > 0;
    options.record_episodes_given = record_episodes->count() > 0;
    const experiments::EvalRequest request = experiments::MakeEvalRequest(options);
    ProgressPrinter printer("eval", a->quiet, 10);
    const std::string label = options.checkpoint.empty() ? options.controller : options.checkpoint;
    const experiments::EvalRun run =
        experiments::RunEval(request, [&printer, &label](int done, int total) {
          printer.Report(label + " episodes", done, total);
        });
    const experiments::ShardSpec& shard = request.shard;
    if (shard.count > 1) {
      const int episodes = options.episodes;
      std::printf("eval: wrote shard %s (episodes %d..%d of %d) to %s\n", shard.ToString().c_str(),
                  shard.begin(episodes), shard.end(episodes) - 1, episodes, request.out.c_str());
      return;
    }
    PrintEvaluation(run.shard, run.result, a->json);
  });
}

}  // namespace uavnav::apps

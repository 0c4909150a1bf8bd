#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "cli_util.h"
#include "commands.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/benchmark.h"
#include "uavnav/hybrid/evaluation.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/recording.h"

namespace uavnav::apps {
namespace {

bool ParseOnOff(const std::string& flag, const std::string& text) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw geometry::ConfigError("command line", flag, "expected on or off, got '" + text + "'");
}

std::string Rate(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f %%", 100.0 * x);
  return buffer;
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Evaluate a baseline or a checkpoint on seeded episodes (DESIGN §7 metrics)");
  cmd->footer("Evaluate a controller on seeded episodes (episode i uses seed S + i, so every method\n"
      "sees the same episodes) and print the metrics of DESIGN §7.");
  struct Args {
    std::string controller, checkpoint, scenario = "configs/scenarios/paper_test.yaml";
    std::string env = "configs/env/hybrid.yaml", supervisor = "off", supervisor_config, episodes_csv;
    std::string record;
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
  controller->excludes(checkpoint);
  cmd->callback([a, env_option, record_episodes] {
    if (a->controller.empty() == a->checkpoint.empty()) {
      throw geometry::ConfigError("command line", "--controller",
                                  "give exactly one of --controller and --checkpoint");
    }
    if (a->seed < 0) throw geometry::ConfigError("command line", "--seed", "must be >= 0");
    // Refuse an unwritable CSV before the evaluation, not after it.
    if (!a->episodes_csv.empty()) {
      const std::filesystem::path folder =
          std::filesystem::absolute(a->episodes_csv).parent_path();
      if (!std::filesystem::is_directory(folder)) {
        throw geometry::ConfigError("command line", "--episodes-csv",
                                    "no folder '" + folder.string() + "' to write into");
      }
    }
    CheckRecordFlags(a->record, record_episodes->count() > 0, a->record_episodes);
    auto scenario =
        std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(a->scenario));
    hybrid::EnvConfig env = hybrid::LoadEnvConfig(a->env);
    // A checkpoint's env settings apply unless --env says otherwise.
    const std::unique_ptr<hybrid::Controller> flyer = hybrid::MakeController(
        a->controller, a->checkpoint, scenario, &env, env_option->count() == 0);
    hybrid::EvaluationConfig config;
    config.episodes = a->episodes;
    config.seed = static_cast<uint64_t>(a->seed);
    config.threads = a->threads;
    config.supervisor = ParseOnOff("--supervisor", a->supervisor);
    if (config.supervisor && !a->supervisor_config.empty()) {
      config.supervisor_config = hybrid::LoadSupervisorConfig(a->supervisor_config);
    }
    config.Validate();
    // A generator scenario has one reference per layout (planned as its layouts are flown).
    planning::Path reference_path;
    if (a->reference && scenario->has_layout()) {
      config.reference_per_layout = true;
    } else if (a->reference) {
      const planning::PlanResult plan = hybrid::PlanReferencePath(scenario, env);
      if (plan.solved()) reference_path = plan.waypoints;
      config.reference_path_length_m = plan.solved() ? plan.length_m : 0.0;
    }
    if (!a->record.empty()) config.record_episodes = std::min(a->record_episodes, config.episodes);

    const int step = std::max(1, config.episodes / 20);
    const hybrid::EvaluationResult result = hybrid::Evaluate(
        scenario, env, *flyer, config, [a, step](int done, int total) {
          if (!a->quiet && (done % step == 0 || done == total)) {
            std::fprintf(stderr, "\reval: %d/%d episodes", done, total);
            if (done == total) std::fprintf(stderr, "\n");
          }
        });
    const std::string name = hybrid::ToString(env.profile) + "/" + flyer->name() +
                             (config.supervisor ? "+supervisor" : "");
    if (!a->episodes_csv.empty()) {
      std::string csv = hybrid::EpisodeCsvHeader();
      for (const hybrid::EpisodeInfo& e : result.episodes) csv += hybrid::EpisodeCsvRow(name, e);
      hybrid::WriteAtomically(a->episodes_csv, csv);
    }
    if (!a->record.empty()) {
      hybrid::Recording recording = hybrid::MakeRecording(*scenario, env, reference_path);
      for (const hybrid::EpisodeRecording& e : result.recordings) {
        recording.episodes.push_back(e);
        recording.episodes.back().method = name;
      }
      hybrid::SaveRecording(recording, a->record);
    }
    if (a->json) {
      Json out;
      out["method"] = name;
      out["scenario"] = scenario->name();
      out["seed"] = config.seed;
      out["reference_path_length"] =
          config.reference_path_length_m > 0 ? Json(config.reference_path_length_m) : Json(nullptr);
      if (config.reference_per_layout) out["reference"] = "per_layout";
      out["metrics"] = hybrid::ToJson(result.metrics);
      if (config.supervisor) out["supervisor"] = hybrid::ToJson(result.supervisor);
      PrintJson(out);
      return;
    }
    const hybrid::Metrics& m = result.metrics;
    std::printf("%s on %s, %d episodes from seed %llu\n", name.c_str(), scenario->name().c_str(),
                m.episodes, static_cast<unsigned long long>(config.seed));
    std::printf("  success %s   collision %s   timeout %s   safety violation %s\n",
                Rate(m.success_rate).c_str(), Rate(m.collision_rate).c_str(),
                Rate(m.timeout_rate).c_str(), Rate(m.safety_violation_rate).c_str());
    std::printf("  mean return %.1f   path %.1f m (ratio to reference %.3f)   time to goal %.1f s\n",
                m.mean_return, m.mean_path_length, m.path_length_ratio, m.mean_time_to_goal);
    std::printf("  min clearance: mean %.2f m, p5 %.2f m, min %.2f m\n", m.min_clearance.mean,
                m.min_clearance.p5, m.min_clearance.min);
    std::printf("  interventions/episode %.2f   supervised steps %.2f %%   %.4f ms/step\n",
                m.interventions_per_episode, 100 * m.supervised_step_fraction, m.ms_per_step);
    if (config.supervisor) {
      const hybrid::SupervisorStats& s = result.supervisor;
      std::printf("  supervisor: %d interventions, %d fallbacks; steps per maneuver:",
                  s.interventions, s.fallbacks);
      for (int k = 0; k < hybrid::kNumManeuvers; ++k) {
        std::printf(" %s %d", hybrid::ToString(static_cast<hybrid::Maneuver>(k)).c_str(),
                    s.maneuver_steps[k]);
      }
      std::printf("\n");
    }
  });
}

}  // namespace uavnav::apps

// `uavnav plan`: an OMPL reference path for a scenario (parsing and printing only).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_util.h"
#include "commands.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/planning/layout_path_check.h"
#include "uavnav/planning/planner_benchmark.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::apps {
namespace {

struct PlanOptions {
  std::string scenario = experiments::EvalOptions{}.scenario;
  std::string planner = "rrtstar";
  double time_s = 1.0;
  uint32_t seed = 1;
  std::optional<long long> episode_seed;
  bool json = false;
  std::string benchmark_log;
  int runs = 10;
};

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

void RunPlan(const PlanOptions& options) {
  // Before any OMPL generator exists: seeds what the library cannot seed itself (InformedRRT*'s
  // ellipsoid sampler, BIT*, the benchmark's runs).
  planning::SeedOmplGlobalRng(options.seed);
  const auto file =
      std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(options.scenario));
  // A generator plans the layout an episode flies (the same one eval and training fly).
  std::shared_ptr<const geometry::Scenario> scenario = file;
  if (options.episode_seed && *options.episode_seed < 0) {
    throw geometry::ConfigError("uavnav plan", "--episode-seed",
                                "must be >= 0, got " + std::to_string(*options.episode_seed));
  }
  const uint64_t episode_seed = options.episode_seed.value_or(0);
  if (file->has_layout() && !options.episode_seed) {
    throw geometry::ConfigError("uavnav plan", "--episode-seed",
                                "missing: " + options.scenario +
                                    " is a layout generator (layout: section); give "
                                    "--episode-seed N to plan the layout episode N flies");
  }
  if (file->has_layout()) {
    scenario = geometry::SampleLayout(*file, geometry::LayoutIndex(*file, episode_seed),
                                      planning::MakeLayoutPathCheck());
  } else if (options.episode_seed) {
    std::fprintf(stderr,
                 "plan: note: %s is a fixed scenario: every episode has the same static obstacles, "
                 "so --episode-seed changes nothing\n",
                 options.scenario.c_str());
  }
  planning::PlannerConfig config;
  config.planner = planning::ParsePlannerType(options.planner, "uavnav plan", "--planner");
  if (!(std::isfinite(options.time_s) && options.time_s > 0)) {
    throw geometry::ConfigError("uavnav plan", "--time",
                                "must be > 0, got " + std::to_string(options.time_s));
  }
  config.time_limit_s = options.time_s;
  config.seed = options.seed;

  const planning::ReferencePlanner planner(scenario, config);
  const planning::PlanResult result = planner.Plan();

  if (!options.benchmark_log.empty()) {
    planning::OmplBenchmarkConfig bench;
    bench.time_limit_s = options.time_s;
    bench.runs = options.runs;
    bench.experiment_name = scenario->name();
    std::cerr << "benchmarking rrtstar, informed_rrtstar, prmstar: " << bench.runs << " runs of "
              << bench.time_limit_s << " s each...\n";
    planning::WriteOmplBenchmarkLog(scenario, config, bench, options.benchmark_log);
    std::cerr << "wrote " << options.benchmark_log << "\n";
  }

  const double straight = (scenario->goal() - scenario->start()).norm();
  if (options.json) {
    Json out;
    out["scenario"] = scenario->name();
    if (file->has_layout()) {
      out["episode_seed"] = episode_seed;
      out["layout_index"] = geometry::LayoutIndex(*file, episode_seed);
    }
    out["start"] = ToJson(scenario->start());
    out["goal"] = ToJson(scenario->goal());
    out["status"] = planning::ToString(result.status);
    out["planner"] = planning::ToString(result.planner);
    out["length"] = result.length_m;
    out["planning_time"] = result.planning_time_s;
    out["min_clearance"] = NumberOrNull(result.min_clearance_m);
    out["waypoints"] = Json::array();
    for (const Eigen::Vector3d& p : result.waypoints) out["waypoints"].push_back(ToJson(p));
    out["first_solution_time"] = NumberOrNull(result.first_solution_time_s);
    out["straight_line_length"] = straight;
    out["seed"] = options.seed;
    out["time_limit"] = options.time_s;
    out["safety_distance"] = config.safety_distance_m;
    PrintJson(out);
    return;
  }
  std::printf("plan %s: %s by %s in %.3f s (first solution %.3f s, %lld iterations)\n",
              scenario->name().c_str(), planning::ToString(result.status).c_str(),
              planning::ToString(result.planner).c_str(), result.planning_time_s,
              result.first_solution_time_s, static_cast<long long>(result.iterations));
  if (result.waypoints.empty()) return;
  std::printf(
      "  length %.2f m (straight line %.2f m, ratio %.3f), min clearance %.2f m "
      "(safety distance %.2f m)\n",
      result.length_m, straight, result.length_m / straight, result.min_clearance_m,
      config.safety_distance_m);
  std::printf("  %zu waypoints:\n", result.waypoints.size());
  for (const Eigen::Vector3d& p : result.waypoints) {
    std::printf("    [%7.2f, %7.2f, %7.2f]\n", p.x(), p.y(), p.z());
  }
}

}  // namespace

void AddPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan", "OMPL reference path around the static obstacles (clearance >= 2 m)");
  auto options = std::make_shared<PlanOptions>();
  auto* scenario_option =
      AddDefaultFileOption(cmd, "--scenario", &options->scenario, "Scenario YAML file");
  cmd->add_option("--planner", options->planner,
                  "rrtstar, informed_rrtstar, prmstar or bitstar (default rrtstar)");
  cmd->add_option("--time", options->time_s, "Planning time limit, seconds (default 1)");
  cmd->add_option("--seed", options->seed,
                  "Seed of the planner's generators and of OMPL's global seed (default 1)");
  cmd->add_option("--episode-seed", options->episode_seed,
                  "For a layout generator (layout: section, e.g. generated_test.yaml): plan the "
                  "layout episode N flies (as eval and scene --seed N draw it); required there");
  cmd->add_flag("--json", options->json, "Print JSON instead of a summary");
  cmd->add_option("--benchmark-log", options->benchmark_log,
                  "Also run ompl::tools::Benchmark (rrtstar, informed_rrtstar, prmstar; --time "
                  "per run) and write its log (Planner Arena format) to this file");
  cmd->add_option("--runs", options->runs, "Runs per planner for --benchmark-log (default 10)");
  cmd->callback([options, scenario_option] {
    UseDefaultFile(scenario_option, &options->scenario);
    RunPlan(*options);
  });
}

}  // namespace uavnav::apps

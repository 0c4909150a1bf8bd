// Planning: reference-path quality (RRT* 0.5 s vs InformedRRT* 10 s, medians of 10 seeds, issue
// 5), the per-step cost of the two baseline controllers on the test scenario, and one decision of
// the RRT* tracker as `uavnav eval` flies it in the generalist's env (issue 23), and the grid
// route of route guidance on kilometre maps with the lattice heuristic against the straight one
// (BM_GridRouteLargeMap/lattice:1 vs :0, issue 33).
//
// The quality runs take ~2 minutes, so they are registered only with
// UAVNAV_BENCH_PLANNER_QUALITY=1 (scripts/bench_planners sets it).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/planning/grid_route.h"
#include "uavnav/planning/layout_path_check.h"
#include "uavnav/planning/planner_benchmark.h"
#include "uavnav/planning/potential_field.h"
#include "uavnav/planning/rrt_star_tracker.h"

namespace {

using uavnav::geometry::Scenario;
using uavnav::geometry::World;
namespace planning = uavnav::planning;

std::shared_ptr<const Scenario> TestScenario() {
  static const auto scenario = std::make_shared<const Scenario>(
      Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/paper_test.yaml"));
  return scenario;
}

// Median length, first-solution time and planning time over 10 seeds (one benchmark iteration
// runs all ten). Only the static obstacles are planned around.
void BM_PlannerQuality(benchmark::State& state, planning::PlannerType type, double time_s) {
  planning::PlannerConfig config;
  config.planner = type;
  config.time_limit_s = time_s;
  const auto scenario = TestScenario();
  planning::PlannerTrials trials;
  for (auto _ : state) trials = planning::RunPlannerTrials(scenario, config, 10, 1);
  const double straight = (scenario->goal() - scenario->start()).norm();
  state.counters["solved_of_10"] = trials.solved;
  state.counters["median_length_m"] = trials.median_length_m;
  state.counters["length_over_straight"] = trials.median_length_m / straight;
  state.counters["median_first_solution_ms"] = 1000.0 * trials.median_first_solution_s;
  double best = 1e9, worst = 0.0;
  for (const auto& r : trials.results) {
    if (!r.solved()) continue;
    best = std::min(best, r.length_m);
    worst = std::max(worst, r.length_m);
  }
  state.counters["min_length_m"] = best;
  state.counters["max_length_m"] = worst;
}

// Time to the first exact RRT* solution on the test scenario (the replanning regime).
void BM_RrtStarFirstSolution(benchmark::State& state) {
  planning::PlannerConfig config;
  config.time_limit_s = 1.0;
  config.iterations_after_first_solution = 0;
  const planning::ReferencePlanner planner(TestScenario(), config);
  planning::PlanQuery query;
  query.start = TestScenario()->start();
  query.goal = TestScenario()->goal();
  int solved = 0;
  for (auto _ : state) {
    ++query.seed_offset;
    solved += planner.Plan(query).solved();
  }
  state.counters["solved_fraction"] = static_cast<double>(solved) / state.iterations();
}

// One controller step (Command + DESIGN §3 kinematics) over consecutive seeded episodes of the
// test scenario; the iteration time is the cost per step. Episodes end at the goal, at contact or
// after 500 steps; the tracker's static plan is made before timing (it is cached per start/goal).
template <class Controller>
void RunControllerSteps(benchmark::State& state, Controller& controller) {
  const auto scenario = TestScenario();
  World world(scenario, 0.3);
  uint64_t seed = 1;
  int step = 0, episodes = 0, successes = 0;
  Eigen::Vector3d p, v;
  auto reset = [&] {
    world.SetEpisode(uavnav::geometry::SampleEpisode(*scenario, seed++));
    p = scenario->start();
    v.setZero();
    step = 0;
    controller.Reset(p, scenario->goal());
    ++episodes;
  };
  reset();
  for (auto _ : state) {
    const double t = 0.1 * step;
    world.SetTime(t);
    const Eigen::Vector3d command = controller.Command(t, p, v, world);
    const Eigen::Vector3d dv = (command - v).cwiseMax(-0.4).cwiseMin(0.4);
    v += dv;
    p += 0.1 * v;
    p.z() = std::max(p.z(), scenario->min_altitude());
    ++step;
    world.SetTime(t + 0.1);
    const bool success = (p - scenario->goal()).norm() < 1.0;
    successes += success;
    if (success || step >= 500 || world.MinClearance(p) <= 0.0) reset();
  }
  state.counters["episodes"] = episodes;
  state.counters["success_fraction"] = static_cast<double>(successes) / std::max(1, episodes - 1);
}

void BM_RrtStarTrackerStep(benchmark::State& state) {
  planning::RrtStarTracker tracker(TestScenario());
  RunControllerSteps(state, tracker);
}

void BM_PotentialFieldStep(benchmark::State& state) {
  planning::PotentialField field;
  RunControllerSteps(state, field);
}

// One decision of the RRT* tracker as `uavnav eval --controller rrtstar_tracker --env
// configs/env/general_rays.yaml --scenario configs/scenarios/generated_test.yaml` flies it (0.5 s
// decisions over 0.1 s physics, descents allowed): Act + UavNavEnv::Step over consecutive
// episodes from seed 1000000, each episode's Reset (a new layout's sampling and the tracker's
// static plan) inside the timing as in eval's ms/step. reuse:1 is the default tracker, reuse:0
// the same with reuse_path off (replans from scratch every second and when blocked).
void BM_RrtStarTrackerDecision(benchmark::State& state) {
  namespace hybrid = uavnav::hybrid;
  static const auto scenario = std::make_shared<const Scenario>(
      Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/generated_test.yaml"));
  const hybrid::EnvConfig env_config =
      hybrid::LoadEnvConfig(UAVNAV_SOURCE_DIR "/configs/env/general_rays.yaml");
  const auto made = hybrid::MakeBaselineController("rrtstar_tracker", scenario, env_config);
  planning::RrtStarTrackerConfig config =
      dynamic_cast<const hybrid::RrtStarTrackerController&>(*made).tracker().config();
  config.reuse_path = state.range(0) != 0;
  hybrid::RrtStarTrackerController controller(scenario, config);
  hybrid::UavNavEnv env(scenario, env_config);
  uint64_t seed = 1000000;
  int episodes = 0, successes = 0;
  long long replans = 0, decisions = 0;
  auto reset = [&] {
    const uavnav::policy::Observation obs = env.Reset(seed);
    hybrid::ResetIn(controller, env, seed++);
    ++episodes;
    return obs;
  };
  uavnav::policy::Observation obs = reset();
  for (auto _ : state) {
    if (!env.running()) {
      successes += env.episode_info().outcome == hybrid::Outcome::kSuccess;
      replans += controller.tracker().stats().replans;
      decisions += controller.tracker().stats().steps;
      obs = reset();
    }
    obs = env.Step(hybrid::ActIn(controller, env, obs)).observation;
  }
  state.counters["episodes_done"] = episodes - 1;
  state.counters["success_fraction"] = static_cast<double>(successes) / std::max(1, episodes - 1);
  state.counters["replans_per_decision"] =
      static_cast<double>(replans) / std::max(1LL, decisions);
}

// One iteration plans the missions of large_train's layouts 0-3 (a training stream: 0.5-1 km
// maps, 500-5000 obstacles, 200 m - 1 km missions; layout generation outside the timing) as
// route guidance does: GridRoutePlanner on the 2 m lattice, the default config, the layout
// built once. Arg lattice: 1 the lattice-distance heuristic (the default), 0 the straight one.
void BM_GridRouteLargeMap(benchmark::State& state) {
  static const std::vector<std::shared_ptr<const Scenario>> layouts = [] {
    const Scenario stream =
        Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/large_train.yaml");
    std::vector<std::shared_ptr<const Scenario>> out;
    for (uint64_t i = 0; i < 4; ++i) {
      out.push_back(uavnav::geometry::SampleLayout(stream, i, planning::MakeLayoutPathCheck()));
    }
    return out;
  }();
  planning::GridRouteConfig config;
  config.resolution_m = 2.0;
  config.straight_heuristic = state.range(0) == 0;
  std::vector<planning::GridRoutePlanner> planners;
  for (const auto& layout : layouts) planners.emplace_back(layout, config);
  int64_t expansions = 0, found = 0, plans = 0;
  double length = 0;
  for (auto _ : state) {
    for (const planning::GridRoutePlanner& planner : planners) {
      const planning::GridRoute route =
          planner.Plan(planner.scenario()->start(), planner.scenario()->goal());
      expansions += route.expansions;
      found += route.found();
      length += planning::PathLength(route.waypoints);
      ++plans;
    }
  }
  state.counters["expansions_per_plan"] = static_cast<double>(expansions) / plans;
  state.counters["found_fraction"] = static_cast<double>(found) / plans;
  state.counters["mean_length_m"] = length / std::max<int64_t>(1, found);
}

BENCHMARK(BM_RrtStarFirstSolution)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridRouteLargeMap)->ArgName("lattice")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RrtStarTrackerDecision)
    ->ArgName("reuse")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(5.0);
BENCHMARK(BM_RrtStarTrackerStep)->Unit(benchmark::kMillisecond)->MinTime(5.0);
BENCHMARK(BM_PotentialFieldStep)->Unit(benchmark::kMicrosecond);

const bool kQualityRegistered = [] {
  const char* flag = std::getenv("UAVNAV_BENCH_PLANNER_QUALITY");
  if (flag == nullptr || std::string(flag) != "1") return false;
  using planning::PlannerType;
  for (const auto& [name, type, time_s] :
       {std::make_tuple("rrtstar/0.5s", PlannerType::kRrtStar, 0.5),
        std::make_tuple("rrtstar/1s", PlannerType::kRrtStar, 1.0),
        std::make_tuple("informed_rrtstar/0.5s", PlannerType::kInformedRrtStar, 0.5),
        std::make_tuple("informed_rrtstar/10s", PlannerType::kInformedRrtStar, 10.0)}) {
    benchmark::RegisterBenchmark((std::string("BM_PlannerQuality/") + name).c_str(),
                                 BM_PlannerQuality, type, time_s)
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
  return true;
}();

}  // namespace

// Cost against the map (DESIGN §8, §15; issue 33): seeded maps of N static and M moving
// obstacles (geometry::RandomMapScenario: boxes, cylinders and spheres over a 0.5–1.4 km
// square, moving spheres on the six trajectory kinds, a 250 m mission across the middle),
// N ∈ {10, 100, 1000, 5000}, M ∈ {10, 100, 500}, with the spatial index (index:1) and without
// it (index:0, geometry::SetSpatialIndexDefault(false) while the env, the planners and the
// ray scene are built: the culled walk over every obstacle of before). Every method flies the
// navigator's env (configs/env/navigator.yaml with navigator_sac.ckpt's settings: egocentric
// observation with 34 rays, 0.5 s decisions over 0.1 s physics); an iteration is one decision
// (action_repeat = 5 physics steps), episode resets excluded (PauseTiming). The flights run a
// fixed number of decisions from seed 0 on (2000, the tracker 1000: about 4 and 2 episodes),
// so that every repetition, and index on and off, time the very same decisions.
//
//   BM_LargeEnvStep            a decision of the straight-to-goal flyer, no supervisor
//                              (FlyDecision: its observation and one env step)
//   BM_LargeSupervisedStep     the same with the supervisor (default config)
//   BM_LargeRayCast            one set of the 34 rays (RayScene::CastMany, 15 m, static
//                              obstacles) from 256 seeded points near the mission line
//   BM_LargeNavigatorDecision  the navigator's decision (hybrid::FlyDecision through a
//                              FlightStack): the observation, its policy (PolicyController,
//                              models/navigator_sac.ckpt, deterministic), the supervisor and one
//                              env step
//   BM_SmallMapNavigatorDecision  the same on an 80 m map of 10 + 10 (today's suites' size)
//   BM_LargeTrackerDecision    the RRT* tracker's decision (MakeBaselineController
//                              "rrtstar_tracker", replans included) with the supervisor
//   BM_LargeEnvMemory          heap and VmRSS growth of one env on a 5000 + 500 map (scenario,
//                              World, FCL shapes, index, env, one Reset); run it alone:
//                              --benchmark_filter=BM_LargeEnvMemory
//
// scripts/bench_large runs them pinned and plots docs/speed_large_maps.png (docs/speed.md).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "uavnav/core/random.h"
#include "uavnav/geometry/random_map.h"
#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/flight_stack.h"
#include "uavnav/hybrid/observation_builder.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/policy_controller.h"
#include "uavnav/hybrid/safety_supervisor.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace {

using namespace uavnav;

constexpr const char* kNavigator = UAVNAV_SOURCE_DIR "/models/navigator_sac.ckpt";

// The map of N static and M moving obstacles (seed 33; side 0: from N), built once per process.
std::shared_ptr<const geometry::Scenario> LargeMap(int num_static, int num_moving,
                                                   double side_m = 0.0) {
  static std::map<std::tuple<int, int, double>, std::shared_ptr<const geometry::Scenario>> maps;
  auto& map = maps[{num_static, num_moving, side_m}];
  if (!map) {
    geometry::RandomMapSpec spec;
    spec.num_static = num_static;
    spec.num_moving = num_moving;
    spec.side_m = side_m;
    if (side_m > 0) spec.mission_m = 0.75 * side_m;
    spec.seed = 33;
    map = geometry::RandomMapScenario(spec);
  }
  return map;
}

// The navigator's env settings: its env file with the checkpoint's recorded ones applied.
hybrid::EnvConfig NavigatorEnv(const hybrid::PolicyController& navigator) {
  return hybrid::ApplyEnvMetadata(
      hybrid::LoadEnvConfig(UAVNAV_SOURCE_DIR "/configs/env/navigator.yaml"), navigator.metadata());
}

// Sets the default of geometry::SpatialIndexDefault for what is built in its lifetime.
class IndexScope {
 public:
  explicit IndexScope(bool on) : before_(geometry::SpatialIndexDefault()) {
    geometry::SetSpatialIndexDefault(on);
  }
  ~IndexScope() { geometry::SetSpatialIndexDefault(before_); }

 private:
  bool before_;
};

struct Args {
  int num_static, num_moving;
  bool indexed;
  explicit Args(const benchmark::State& state)
      : num_static(static_cast<int>(state.range(0))),
        num_moving(static_cast<int>(state.range(1))),
        indexed(state.range(2) != 0) {}
};

// Flies decisions of `controller` through a FlightStack (with the supervisor when asked) until
// the benchmark stops; an episode that ends is followed, untimed, by the next seed's.
void FlyDecisions(benchmark::State& state, hybrid::UavNavEnv& env,
                  std::unique_ptr<hybrid::Controller> controller, bool supervised) {
  hybrid::FlightStack stack(std::move(controller),
                            supervised ? std::optional<hybrid::SupervisorConfig>(
                                             hybrid::SupervisorConfig{})
                                       : std::nullopt);
  uint64_t seed = 0;
  const auto reset = [&] {
    env.Reset(seed);
    hybrid::ResetFlight(env, stack, seed);
    ++seed;
  };
  reset();
  for (auto _ : state) {
    if (!env.running()) {
      state.PauseTiming();
      reset();
      state.ResumeTiming();
    }
    const policy::StepResult r = hybrid::FlyDecision(env, stack);
    benchmark::DoNotOptimize(r.reward);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(seed);
  state.counters["indexed"] = env.world().indexed() ? 1 : 0;
  const hybrid::SafetySupervisor* supervisor = stack.supervisor();
  if (supervisor && supervisor->stats().steps > 0) {
    state.counters["supervised_fraction"] =
        static_cast<double>(supervisor->stats().supervised_steps) / supervisor->stats().steps;
  }
}

void RunStraight(benchmark::State& state, bool supervised) {
  const Args args(state);
  const IndexScope scope(args.indexed);
  const hybrid::PolicyController navigator(kNavigator);
  const auto scenario = LargeMap(args.num_static, args.num_moving);
  hybrid::UavNavEnv env(scenario, NavigatorEnv(navigator));
  FlyDecisions(state, env, std::make_unique<hybrid::StraightController>(), supervised);
}

void BM_LargeEnvStep(benchmark::State& state) { RunStraight(state, false); }
void BM_LargeSupervisedStep(benchmark::State& state) { RunStraight(state, true); }

void FlyNavigator(benchmark::State& state, std::shared_ptr<const geometry::Scenario> map,
                  bool indexed) {
  const IndexScope scope(indexed);
  auto navigator = std::make_unique<hybrid::PolicyController>(kNavigator);
  hybrid::UavNavEnv env(std::move(map), NavigatorEnv(*navigator));
  FlyDecisions(state, env, std::move(navigator), true);
}

void BM_LargeNavigatorDecision(benchmark::State& state) {
  const Args args(state);
  FlyNavigator(state, LargeMap(args.num_static, args.num_moving), args.indexed);
}

// The navigator's decision on a small dense map, the size of today's suites: 10 static and 10
// moving obstacles over 80 m × 80 m (a 60 m mission), with and without the index (the same
// path below World::kIndexMinObstacles): the other reference for the 5000 + 500 cost.
void BM_SmallMapNavigatorDecision(benchmark::State& state) {
  FlyNavigator(state, LargeMap(10, 10, 80.0), state.range(0) != 0);
}
BENCHMARK(BM_SmallMapNavigatorDecision)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("index")
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);

void BM_LargeTrackerDecision(benchmark::State& state) {
  const Args args(state);
  const IndexScope scope(args.indexed);
  const hybrid::PolicyController navigator(kNavigator);
  const auto scenario = LargeMap(args.num_static, args.num_moving);
  const hybrid::EnvConfig config = NavigatorEnv(navigator);
  hybrid::UavNavEnv env(scenario, config);
  FlyDecisions(state, env, hybrid::MakeBaselineController("rrtstar_tracker", scenario, config),
               true);
}

void BM_LargeRayCast(benchmark::State& state) {
  const Args args(state);
  const IndexScope scope(args.indexed);
  const auto scenario = LargeMap(args.num_static, args.num_moving);
  const geometry::World world(scenario, 0.3);
  const geometry::RayScene scene = geometry::RayScene::FromWorld(world, geometry::RayTargets::kStatic);
  // Points within 10 m of the mission line (where the flights go), seeded.
  std::vector<Eigen::Vector3d> points;
  core::Rng rng(2024);
  for (int k = 0; k < 256; ++k) {
    const Eigen::Vector3d on = scenario->start() + rng.Uniform() * (scenario->goal() - scenario->start());
    points.push_back(on + Eigen::Vector3d(rng.Uniform(-10, 10), rng.Uniform(-10, 10),
                                          rng.Uniform(-5, 5)));
  }
  const std::vector<Eigen::Vector3d>& directions = hybrid::ObservationBuilder::RayDirections();
  std::vector<double> ranges(directions.size());
  size_t next = 0;
  for (auto _ : state) {
    scene.CastMany(points[next], directions, 15.0, ranges.data());
    benchmark::DoNotOptimize(ranges.data());
    next = (next + 1) & 255;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["indexed"] = scene.indexed() ? 1 : 0;
}

void LargeArgs(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{10, 100, 1000, 5000}, {10, 100, 500}, {0, 1}})->ArgNames({"N", "M", "index"});
}
BENCHMARK(BM_LargeEnvStep)->Apply(LargeArgs)->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LargeSupervisedStep)->Apply(LargeArgs)->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LargeRayCast)->Apply(LargeArgs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LargeNavigatorDecision)
    ->Apply(LargeArgs)
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LargeTrackerDecision)
    ->Apply(LargeArgs)
    ->Iterations(1000)
    ->Unit(benchmark::kMicrosecond);

// The process's resident set, kB (/proc/self/status VmRSS).
double ResidentKb() {
  FILE* status = std::fopen("/proc/self/status", "r");
  if (!status) return -1;
  char line[256];
  double kb = -1;
  while (std::fgets(line, sizeof(line), status)) {
    if (std::strncmp(line, "VmRSS:", 6) == 0) kb = std::atof(line + 6);
  }
  std::fclose(status);
  return kb;
}

// Bytes the allocator has handed out and not got back (small blocks and mmapped ones).
double HeapInUseBytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd);
}

void BM_LargeEnvMemory(benchmark::State& state) {
  const hybrid::PolicyController navigator(kNavigator);
  const hybrid::EnvConfig config = NavigatorEnv(navigator);
  for (auto _ : state) {
    const double rss0 = ResidentKb();
    const double heap0 = HeapInUseBytes();
    geometry::RandomMapSpec spec;
    spec.num_static = 5000;
    spec.num_moving = 500;
    spec.seed = 34;  // not the cached maps: built here
    const auto scenario = geometry::RandomMapScenario(spec);
    const double heap1 = HeapInUseBytes();
    hybrid::UavNavEnv env(scenario, config);
    env.Reset(0);
    const double heap2 = HeapInUseBytes();
    const double rss2 = ResidentKb();
    state.counters["scenario_heap_MB"] = (heap1 - heap0) / 1e6;
    state.counters["env_heap_MB"] = (heap2 - heap1) / 1e6;
    state.counters["total_heap_MB"] = (heap2 - heap0) / 1e6;
    state.counters["rss_growth_MB"] = (rss2 - rss0) / 1e3;
  }
}
BENCHMARK(BM_LargeEnvMemory)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

// BM_EnvStep: UavNavEnv::Step throughput on the test scenario (DESIGN §8: ≥ 300 000 steps/s on
// one core). Random actions from a fixed-seed generator, drawn before timing; the env is reset
// (next seed) whenever an episode ends. BM_EnvStep_Rays: the same with the `rays` observation
// (34 ray casts against the 5 static obstacles and the walls, and the 3 nearest moving ones).
// BM_EnvReset: UavNavEnv::Reset on a fixed scenario (paper_test: subset and phases only, the
// World kept) and on the generator generated_test.yaml, where a new layout (seed +=
// episodes_per_layout) builds a new World: sampling, constraint checks and the OMPL path check;
// mode 2 resets within one layout (9 of 10 resets of a suite with episodes_per_layout 10).

#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace {

using uavnav::hybrid::EnvConfig;
using uavnav::hybrid::UavNavEnv;

// Steps the env with random actions until the benchmark stops.
void RunEnvSteps(benchmark::State& state, const EnvConfig& config) {
  auto scenario =
      std::make_shared<const uavnav::geometry::Scenario>(uavnav::geometry::Scenario::LoadFile(
          std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
  UavNavEnv env(scenario, config);

  constexpr int kActions = 4096;
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<uavnav::policy::Action> actions(kActions, uavnav::policy::Action(3));
  for (auto& a : actions) a << uniform(rng), uniform(rng), uniform(rng);

  uint64_t seed = 0;
  env.Reset(seed);
  int next = 0;
  int64_t episodes = 0;
  for (auto _ : state) {
    uavnav::policy::StepResult r = env.Step(actions[next]);
    benchmark::DoNotOptimize(r.reward);
    next = (next + 1) & (kActions - 1);
    if (r.terminated || r.truncated) {
      env.Reset(++seed);
      ++episodes;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(episodes);
  state.counters["obstacles"] = static_cast<double>(env.world().active().size());
}

void BM_EnvStep(benchmark::State& state) {
  EnvConfig config;  // hybrid profile, paper15
  if (state.range(0) == 1) config.observation = uavnav::hybrid::ObservationType::kExtended27;
  RunEnvSteps(state, config);
}
BENCHMARK(BM_EnvStep)->Arg(0)->Arg(1)->ArgName("extended27");

void BM_EnvStep_Rays(benchmark::State& state) {
  EnvConfig config;  // hybrid profile
  config.observation = uavnav::hybrid::ObservationType::kRays;
  config.action_repeat = static_cast<int>(state.range(0));
  RunEnvSteps(state, config);
}
// action_repeat 1 (an observation every physics step) and 5 (every 0.5 s, the measured lead).
BENCHMARK(BM_EnvStep_Rays)->Arg(1)->Arg(5)->ArgName("action_repeat");

// Arg: 0 = paper_test, 1 = generated_test with a new layout every reset, 2 = generated_test
// within one layout.
void BM_EnvReset(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  const std::string file = mode == 0 ? "paper_test.yaml" : "generated_test.yaml";
  auto scenario =
      std::make_shared<const uavnav::geometry::Scenario>(uavnav::geometry::Scenario::LoadFile(
          std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/" + file));
  UavNavEnv env(scenario, EnvConfig{});
  const uint64_t per_layout = scenario->has_layout() ? scenario->layout()->episodes_per_layout : 1;
  uint64_t seed = 1000000;
  env.Reset(seed);
  for (auto _ : state) {
    // paper_test: the next seed; new layout: the next layout's first seed; same layout: the
    // seeds of layout 100000 in turn.
    if (mode == 0) seed += 1;
    if (mode == 1) seed += per_layout;
    if (mode == 2) seed = 1000000 + (seed + 1 - 1000000) % per_layout;
    benchmark::DoNotOptimize(env.Reset(seed));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EnvReset)->Arg(0)->Arg(1)->Arg(2)->ArgName("mode")->Unit(benchmark::kMicrosecond);

}  // namespace

// BM_EnvStep: UavNavEnv::Step throughput on the test scenario (DESIGN §8: ≥ 300 000 steps/s on
// one core). Random actions from a fixed-seed generator, drawn before timing; the env is reset
// (next seed) whenever an episode ends. BM_EnvStep_Rays: the same with the `rays` observation
// (34 ray casts against the 5 static obstacles and the walls, and the 3 nearest moving ones).
// BM_EnvStepExhaustive: BM_EnvStep with every exact clearance computed each physics step
// (UavNavEnv::set_exhaustive_clearances), the same states and outputs: what culling saves
// (DESIGN §8: BM_EnvStep ≤ 0.5 × this). BM_EnvStepInTurn: 64 of BM_EnvStep's envs stepped in turn, on one thread and on two.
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

// Steps `envs` envs in turn with random actions until the benchmark stops (each thread of a
// multi-threaded run its own envs, seeds apart).
void RunEnvSteps(benchmark::State& state, const EnvConfig& config, int envs = 1,
                 bool exhaustive = false) {
  auto scenario =
      std::make_shared<const uavnav::geometry::Scenario>(uavnav::geometry::Scenario::LoadFile(
          std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
  std::vector<std::unique_ptr<UavNavEnv>> env;
  uint64_t seed = static_cast<uint64_t>(state.thread_index()) * 1000000;
  for (int i = 0; i < envs; ++i) {
    env.push_back(std::make_unique<UavNavEnv>(scenario, config));
    env.back()->set_exhaustive_clearances(exhaustive);
    env.back()->Reset(seed + static_cast<uint64_t>(i));
  }
  seed += static_cast<uint64_t>(envs) - 1;  // the last seed used

  constexpr int kActions = 4096;
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  std::vector<uavnav::policy::Action> actions(kActions, uavnav::policy::Action(3));
  for (auto& a : actions) a << uniform(rng), uniform(rng), uniform(rng);

  int next = 0;
  int turn = 0;
  int64_t episodes = 0;
  for (auto _ : state) {
    UavNavEnv& e = *env[turn];
    uavnav::policy::StepResult r = e.Step(actions[next]);
    benchmark::DoNotOptimize(r.reward);
    next = (next + 1) & (kActions - 1);
    if (r.terminated || r.truncated) {
      e.Reset(++seed);
      ++episodes;
    }
    if (++turn == envs) turn = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["episodes"] = static_cast<double>(episodes);  // summed over the threads
  state.counters["obstacles"] = benchmark::Counter(
      static_cast<double>(env[0]->world().active().size()), benchmark::Counter::kAvgThreads);
}

void BM_EnvStep(benchmark::State& state) {
  EnvConfig config;  // hybrid profile, paper15
  if (state.range(0) == 1) config.observation = uavnav::hybrid::ObservationType::kExtended27;
  RunEnvSteps(state, config);
}
BENCHMARK(BM_EnvStep)->Arg(0)->Arg(1)->ArgName("extended27");

void BM_EnvStepExhaustive(benchmark::State& state) {
  EnvConfig config;  // as BM_EnvStep
  if (state.range(0) == 1) config.observation = uavnav::hybrid::ObservationType::kExtended27;
  RunEnvSteps(state, config, 1, true);
}
BENCHMARK(BM_EnvStepExhaustive)->Arg(0)->Arg(1)->ArgName("extended27");

// A VectorEnv's work without Python: 64 envs stepped in turn, on one thread and shared out
// between two (each its 32; items_per_second counts both). What the Python VectorEnv(64) can
// reach at best on this machine; against BM_EnvStep, what stepping many envs (more memory than
// the caches) and two busy cores cost.
void BM_EnvStepInTurn(benchmark::State& state) {
  RunEnvSteps(state, EnvConfig{}, static_cast<int>(state.range(0)) / state.threads());
}
BENCHMARK(BM_EnvStepInTurn)->Arg(64)->ArgName("envs")->Threads(1)->Threads(2)->UseRealTime();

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

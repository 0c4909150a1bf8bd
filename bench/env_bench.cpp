// BM_EnvStep: UavNavEnv::Step throughput on the test scenario (DESIGN §8: ≥ 300 000 steps/s on
// one core). Random actions from a fixed-seed generator, drawn before timing; the env is reset
// (next seed) whenever an episode ends.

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

void BM_EnvStep(benchmark::State& state) {
  auto scenario =
      std::make_shared<const uavnav::geometry::Scenario>(uavnav::geometry::Scenario::LoadFile(
          std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
  EnvConfig config;  // hybrid profile, paper15
  if (state.range(0) == 1) config.observation = uavnav::hybrid::ObservationType::kExtended27;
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
BENCHMARK(BM_EnvStep)->Arg(0)->Arg(1)->ArgName("extended27");

}  // namespace

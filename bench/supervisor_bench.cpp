// Cost of the safety supervisor per step: the straight-line flyer on the test scenario with and
// without it (DESIGN §8: a supervised step ≤ 3 × an unsupervised one). BM_StraightFlyerStep-
// Exhaustive: the same with every clearance computed (UavNavEnv::set_exhaustive_clearances,
// SafetySupervisor::set_exhaustive): the same decisions, what culling saves.
#include <memory>

#include <benchmark/benchmark.h>

#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/simulated_flight.h"

namespace {

using namespace uavnav;

std::shared_ptr<const geometry::Scenario> TestScenario() {
  static const auto scenario = std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/paper_test.yaml"));
  return scenario;
}

// range(0) = 1: supervised. Episodes restart at their end with the next seed.
void RunStraightFlyer(benchmark::State& state, bool exhaustive) {
  const bool supervised = state.range(0) != 0;
  hybrid::UavNavEnv env(TestScenario(), hybrid::EnvConfig{});
  hybrid::StraightController straight;
  hybrid::SafetySupervisor supervisor{hybrid::SupervisorConfig{}};
  env.set_exhaustive_clearances(exhaustive);
  supervisor.set_exhaustive(exhaustive);
  uint64_t seed = 0;
  policy::Observation obs = env.Reset(seed);
  supervisor.Reset();
  for (auto _ : state) {
    if (!env.running()) {
      obs = env.Reset(++seed);
      supervisor.Reset();
    }
    const policy::Action a = hybrid::ActIn(straight, env, obs);
    obs = supervised ? hybrid::SupervisedStep(env, supervisor, a).observation : env.Step(a).observation;
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetItemsProcessed(state.iterations());
  if (supervised) {
    state.counters["supervised_fraction"] =
        static_cast<double>(supervisor.stats().supervised_steps) / supervisor.stats().steps;
  }
}

void BM_StraightFlyerStep(benchmark::State& state) { RunStraightFlyer(state, false); }
BENCHMARK(BM_StraightFlyerStep)->Arg(0)->Arg(1);

void BM_StraightFlyerStepExhaustive(benchmark::State& state) { RunStraightFlyer(state, true); }
BENCHMARK(BM_StraightFlyerStepExhaustive)->Arg(0)->Arg(1);

}  // namespace

// BM_TrainStep: wall time per decision of SAC training on configs/train/general_sac.yaml's env
// (generated layouts, rays, 0.5 s decisions) and agent: one decision of the env plus its
// update (updates_per_step: 1), through policy::Trainer on one thread (update_threads: 1).
// BM_TrainStep_Parallel: the same with update_threads: 2 (the batch's halves on two threads).
//
// Each repetition starts a fresh run from the config's seed, fills the replay buffer with its
// learning_starts random steps (untimed), then times kEpisodes training episodes: one benchmark
// iteration is one episode, and its time is reported per decision (the episode's wall time
// over its decisions, UseManualTime), so that `Time` reads as time per decision.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#include "uavnav/experiments/training.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/trainer.h"

namespace {

namespace policy = uavnav::policy;

constexpr int kEpisodes = 4;

void RunTrainSteps(benchmark::State& state, int threads) {
  uavnav::experiments::TrainingConfig config = uavnav::experiments::LoadTrainingConfig(
      std::string(UAVNAV_SOURCE_DIR) + "/configs/train/general_sac.yaml");
  config.trainer.update_threads = threads;
  auto scenario = std::make_shared<const uavnav::geometry::Scenario>(
      uavnav::geometry::Scenario::LoadFile(config.scenario));
  uavnav::hybrid::UavNavEnv env(scenario, uavnav::hybrid::LoadEnvConfig(config.env));
  policy::Rng init(policy::MixSeed(config.trainer.seed, 0x1417));
  auto agent =
      policy::MakeAgent(config.agent, env.observation_dim(), env.action_dim(), init);
  policy::Trainer trainer(config.trainer, env.observation_dim(), env.action_dim());
  // Untimed: the random steps before learning starts (no updates).
  policy::TrainLimits warmup;
  warmup.max_env_steps = config.trainer.learning_starts;
  trainer.Train(env, *agent, warmup);

  int64_t decisions = 0;
  for (auto _ : state) {
    const int64_t before = trainer.env_steps();
    policy::TrainLimits limits;
    limits.max_episodes = trainer.episode() + 1;
    const auto start = std::chrono::steady_clock::now();
    trainer.Train(env, *agent, limits);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int64_t steps = trainer.env_steps() - before;
    decisions += steps;
    state.SetIterationTime(seconds / static_cast<double>(steps));
  }
  state.counters["decisions"] = static_cast<double>(decisions);
  state.counters["obs_dim"] = env.observation_dim();
}

void BM_TrainStep(benchmark::State& state) { RunTrainSteps(state, 1); }
void BM_TrainStep_Parallel(benchmark::State& state) { RunTrainSteps(state, 2); }

}  // namespace

BENCHMARK(BM_TrainStep)->Iterations(kEpisodes)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrainStep_Parallel)
    ->Iterations(kEpisodes)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

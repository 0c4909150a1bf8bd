// Learning: SAC, TD3 and DDPG each solve Pendulum swing-up (Gymnasium's dynamics) within
// 20 000 environment steps: mean deterministic return over 10 episodes better than -200
// (random actions score about -1200; the public reference SAC reaches about -157).
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>

#include "test_helpers.h"
#include "uavnav/policy/trainer.h"

namespace uavnav::policy {
namespace {

constexpr int64_t kEnvSteps = 20000;
constexpr uint64_t kEvaluationSeed = 777;

double TrainAndEvaluate(const AgentConfig& agent_config, uint64_t seed, int updates_per_step = 1) {
  testing::Pendulum env;
  Rng init(seed);
  auto agent = MakeAgent(agent_config, env.observation_dim(), env.action_dim(), init);
  TrainerConfig config;
  config.seed = seed;
  config.learning_starts = 1000;
  config.updates_per_step = updates_per_step;
  // The paper's exploration mechanism, with a smaller ε: Pendulum episodes are only 200 steps
  // and 100 episodes long in total, so the paper's ε_0 = 0.5 would barely decay.
  config.exploration.epsilon_initial = 0.1;
  config.exploration.noise_sigma0 = 0.1;
  config.lr_schedule.type = "constant";
  Trainer trainer(config, env.observation_dim(), env.action_dim());
  const auto start = std::chrono::steady_clock::now();
  trainer.Train(env, *agent, {kEnvSteps});
  // The same 10 evaluation episodes for every algorithm.
  const EvaluationResult eval = Evaluate(env, *agent, 10, kEvaluationSeed);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "learning %s: %lld env steps, %lld updates, mean deterministic return %.1f (%.1f s)\n",
      agent->algorithm().c_str(), static_cast<long long>(trainer.env_steps()),
      static_cast<long long>(agent->update_steps()), eval.mean_return, seconds);
  std::printf("  returns:");
  for (double r : eval.returns) std::printf(" %.0f", r);
  std::printf("\n");
  CHECK(trainer.env_steps() == kEnvSteps);
  return eval.mean_return;
}

TEST_CASE("SAC (default 2x256) solves Pendulum in 20k steps", "[learning][sac]") {
  AgentConfig c;
  c.algorithm = "sac";
  c.actor_lr = c.critic_lr = c.alpha_lr = 1e-3;
  CHECK(TrainAndEvaluate(c, 1) > -200.0);
}

TEST_CASE("TD3 (2x128) solves Pendulum in 20k steps", "[learning][td3]") {
  AgentConfig c;
  c.algorithm = "td3";
  c.actor_hidden = c.critic_hidden = {128, 128};
  c.actor_lr = c.critic_lr = 1e-3;
  CHECK(TrainAndEvaluate(c, 2) > -200.0);
}

TEST_CASE("DDPG (2x64) solves Pendulum in 20k steps", "[learning][ddpg]") {
  AgentConfig c;
  c.algorithm = "ddpg";
  c.actor_hidden = c.critic_hidden = {64, 64};
  c.actor_lr = c.critic_lr = 1e-3;
  CHECK(TrainAndEvaluate(c, 3) > -200.0);
}

}  // namespace
}  // namespace uavnav::policy

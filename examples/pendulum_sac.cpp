// Train SAC on your own task (here Pendulum swing-up): implement Environment, call Train.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "uavnav/policy/agent.h"
#include "uavnav/policy/trainer.h"

namespace policy = uavnav::policy;

class Pendulum : public policy::Environment {
 public:
  int observation_dim() const override { return 3; }
  int action_dim() const override { return 1; }
  policy::Observation Reset(uint64_t seed) override {
    policy::Rng rng(seed);  // the same seed gives the same episode
    theta_ = rng.Uniform(-M_PI, M_PI), speed_ = rng.Uniform(-1, 1), steps_ = 0;
    return Observe();
  }
  policy::StepResult Step(const Eigen::Ref<const policy::Action>& action) override {
    const double u = 2.0 * std::clamp<double>(action(0), -1, 1);  // torque, N·m
    const double th = std::remainder(theta_, 2 * M_PI);
    const double reward = -(th * th + 0.1 * speed_ * speed_ + 0.001 * u * u);
    speed_ = std::clamp(speed_ + (15.0 * std::sin(theta_) + 3.0 * u) * 0.05, -8.0, 8.0);
    theta_ += speed_ * 0.05;
    return {Observe(), reward, /*terminated=*/false, /*truncated=*/++steps_ >= 200};
  }

 private:
  policy::Observation Observe() const {
    return Eigen::Vector3f(std::cos(theta_), std::sin(theta_), speed_);
  }
  double theta_ = 0, speed_ = 0;
  int steps_ = 0;
};

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 20000;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;  // per update: 1 or 2
  Pendulum env;
  policy::AgentConfig agent_config;  // SAC, 2x256, Table 2 defaults
  agent_config.actor_lr = agent_config.critic_lr = agent_config.alpha_lr = 1e-3;
  policy::Rng init(1);
  auto agent = policy::MakeAgent(agent_config, env.observation_dim(), env.action_dim(), init);
  policy::TrainerConfig config;
  config.exploration.epsilon_initial = 0.1;
  config.lr_schedule.type = "constant";
  config.update_threads = threads;
  policy::Trainer trainer(config, env.observation_dim(), env.action_dim());
  trainer.Train(env, *agent, {steps}, [](const policy::EpisodeStats& s) {
    if (s.episode % 10 == 9)
      std::printf("episode %4lld  steps %6lld  return %8.1f  alpha %.3f\n",
                  (long long)s.episode + 1, (long long)s.env_steps, s.episode_return, s.alpha);
    return true;
  });
  agent->Save("pendulum_sac.ckpt", {{"task", "pendulum"}});
  const auto eval = policy::Evaluate(env, *agent, 10, /*seed=*/1234);
  std::printf("deterministic mean return over 10 episodes: %.1f\n", eval.mean_return);
  return 0;
}

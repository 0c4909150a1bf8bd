// Writes the checkpoint seeds of tests/fuzz/corpus/checkpoint (README "Sanitizers and
// fuzzing"): tiny agent, policy and resumable files of SAC, TD3 and DDPG (the shipped checkpoints
// are megabytes), made by the library's own writers so that they stay valid files of the current
// format. Usage: uavnav_fuzz_make_checkpoint_seeds <source>/tests/fuzz/corpus/checkpoint

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>

#include "uavnav/policy/agent.h"
#include "uavnav/policy/trainer.h"

namespace {

namespace fs = std::filesystem;
using uavnav::policy::Action;
using uavnav::policy::Observation;

// Three observations, two actions, five steps an episode: enough to fill a replay buffer.
class TinyEnv : public uavnav::policy::Environment {
 public:
  int observation_dim() const override { return 3; }
  int action_dim() const override { return 2; }
  Observation Reset(uint64_t seed) override {
    step_ = 0;
    return Observation::Constant(3, static_cast<float>(seed % 7) * 0.1f);
  }
  uavnav::policy::StepResult Step(const Eigen::Ref<const Action>& action) override {
    ++step_;
    uavnav::policy::StepResult r;
    r.observation = Observation::Constant(3, action.sum() * 0.5f);
    r.reward = -action.squaredNorm();
    r.terminated = step_ == 5;
    return r;
  }

 private:
  int step_ = 0;
};

void WriteCheckpoints(const fs::path& dir) {
  fs::create_directories(dir);
  for (const char* algorithm : {"sac", "td3", "ddpg"}) {
    uavnav::policy::AgentConfig config;
    config.algorithm = algorithm;
    config.actor_hidden = {4};
    config.critic_hidden = {4};
    config.batch_size = 4;
    uavnav::policy::Rng rng(1);
    auto agent = uavnav::policy::MakeAgent(config, 3, 2, rng);
    const uavnav::policy::Metadata metadata = {{"profile", "hybrid"}, {"observation", "extended27"}};
    agent->Save((dir / (std::string(algorithm) + ".ckpt")).string(), metadata);
    agent->SavePolicy((dir / (std::string(algorithm) + ".policy")).string(), metadata);
    uavnav::policy::TrainerConfig trainer_config;
    trainer_config.replay_capacity = 16;  // kSeedReplayCapacity of checkpoint_fuzz.cpp
    trainer_config.learning_starts = 4;
    uavnav::policy::Trainer trainer(trainer_config, 3, 2);
    TinyEnv env;
    uavnav::policy::TrainLimits limits;
    limits.max_episodes = 2;
    trainer.Train(env, *agent, limits);
    trainer.SaveCheckpoint((dir / (std::string(algorithm) + "_resumable.ckpt")).string(), *agent,
                           metadata);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: uavnav_fuzz_make_checkpoint_seeds <source>/tests/fuzz/corpus/checkpoint\n";
    return 2;
  }
  WriteCheckpoints(argv[1]);
  return 0;
}

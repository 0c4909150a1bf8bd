// Writes the binary seed inputs of tests/fuzz/corpus (README "Sanitizers and fuzzing"): tiny
// checkpoints (the shipped ones are megabytes) and a small recording, each made by the library's
// own writers so that they stay valid files of the current formats.
// Usage: uavnav_fuzz_make_seeds <source>/tests/fuzz/corpus

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/recording.h"
#include "uavnav/hybrid/uav_nav_env.h"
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

void WriteRecording(const fs::path& source, const fs::path& dir) {
  fs::create_directories(dir);
  auto scenario = std::make_shared<const uavnav::geometry::Scenario>(
      uavnav::geometry::Scenario::LoadFile((source / "configs/scenarios/paper_test.yaml").string()));
  const uavnav::hybrid::EnvConfig config =
      uavnav::hybrid::LoadEnvConfig((source / "configs/env/hybrid.yaml").string());
  uavnav::hybrid::UavNavEnv env(scenario, config);
  uavnav::hybrid::Recording recording = uavnav::hybrid::MakeRecording(
      *scenario, config, {scenario->start(), Eigen::Vector3d(30, 30, 8), scenario->goal()});
  uavnav::hybrid::EpisodeRecorder recorder;
  for (uint64_t seed : {1000000, 1000001}) {
    env.Reset(seed);
    recorder.Begin(env, seed);
    uavnav::hybrid::SupervisorDecision decision;
    decision.trigger = uavnav::hybrid::Trigger::kClearance;
    decision.maneuver = uavnav::hybrid::Maneuver::kClimb;
    for (int k = 0; k < 4; ++k) {
      env.Step(Action::Constant(env.action_dim(), 0.5f));
      recorder.Record(env, seed == 1000001 && k == 2 ? &decision : nullptr);
    }
    uavnav::hybrid::EpisodeRecording episode = recorder.Finish(env);
    episode.method = seed == 1000000 ? "hybrid/straight" : "hybrid/straight+supervisor";
    recording.episodes.push_back(episode);
  }
  uavnav::hybrid::SaveRecording(recording, (dir / "two_episodes.json").string());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: uavnav_fuzz_make_seeds <source>/tests/fuzz/corpus\n";
    return 2;
  }
  const fs::path corpus = argv[1];
  WriteCheckpoints(corpus / "checkpoint");
  WriteRecording(corpus.parent_path().parent_path().parent_path(), corpus / "recording");
  return 0;
}

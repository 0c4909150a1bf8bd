// Writes the recording seed of tests/fuzz/corpus/recording (README "Sanitizers and fuzzing"):
// two short episodes on paper_test with a reference path and one supervised step, written by the
// library's own writer so that it stays a valid file of the current format.
// Usage: uavnav_fuzz_make_recording_seed <source> <source>/tests/fuzz/corpus/recording

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/recording.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace {

namespace fs = std::filesystem;
using uavnav::policy::Action;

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
  if (argc != 3) {
    std::cerr << "usage: uavnav_fuzz_make_recording_seed <source> <source>/tests/fuzz/corpus/recording\n";
    return 2;
  }
  WriteRecording(argv[1], argv[2]);
  return 0;
}

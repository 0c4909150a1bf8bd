#include <cstdio>
#include <fstream>

#include "training_internal.h"
#include "uavnav/experiments/training.h"

namespace uavnav::experiments::internal {

const char* const kValidationHeader =
    "episode,success_rate,collision_rate,timeout_rate,mean_return,mean_final_goal_distance,best";

Validation Validate(hybrid::UavNavEnv& env, policy::Agent& agent, int64_t episodes,
                    int64_t at_episode) {
  Validation v;
  v.episode = at_episode;
  policy::Rng unused(0);  // deterministic actions draw nothing
  policy::Action action(env.action_dim());
  for (int64_t i = 0; i < episodes; ++i) {
    policy::Observation obs = env.Reset(kValidationSeed + static_cast<uint64_t>(i));
    for (;;) {
      agent.ActInto(obs, true, unused, action);
      policy::StepResult r = env.Step(action);
      if (r.terminated || r.truncated) break;
      obs = std::move(r.observation);
    }
    const hybrid::EpisodeInfo& info = env.episode_info();
    const double w = 1.0 / static_cast<double>(episodes);
    v.success_rate += w * (info.outcome == hybrid::Outcome::kSuccess);
    v.collision_rate += w * (info.outcome == hybrid::Outcome::kCollision);
    v.timeout_rate += w * (info.outcome == hybrid::Outcome::kTimeout);
    v.mean_return += w * info.episode_return;
    v.mean_final_goal_distance += w * info.final_goal_distance_m;
  }
  return v;
}

std::vector<Validation> TruncateValidation(const std::string& path, int64_t last_episode) {
  std::vector<Validation> kept;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    Validation v;
    long long episode = 0;
    if (std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf,%lf,%lf", &episode, &v.success_rate,
                    &v.collision_rate, &v.timeout_rate, &v.mean_return,
                    &v.mean_final_goal_distance) != 6 ||
        episode > last_episode) {
      break;
    }
    v.episode = episode;
    kept.push_back(v);
  }
  return kept;
}

std::string ValidationRow(const Validation& v, bool best) {
  char row[256];
  std::snprintf(row, sizeof(row), "%lld,%.4f,%.4f,%.4f,%.6g,%.4f,%d\n",
                static_cast<long long>(v.episode), v.success_rate, v.collision_rate, v.timeout_rate,
                v.mean_return, v.mean_final_goal_distance, static_cast<int>(best));
  return row;
}

}  // namespace uavnav::experiments::internal

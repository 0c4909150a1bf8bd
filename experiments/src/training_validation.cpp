#include <cstdio>
#include <fstream>

#include "training_env.h"
#include "training_internal.h"
#include "uavnav/experiments/training.h"

namespace uavnav::experiments::internal {

const char* const kValidationHeader =
    "episode,success_rate,collision_rate,timeout_rate,mean_return,mean_final_goal_distance,"
    "safety_violation_rate,best";

Validation Validate(TrainingEnv& env, policy::Agent& agent, const std::vector<int64_t>& episodes,
                    int64_t at_episode) {
  Validation v;
  v.episode = at_episode;
  int64_t total = 0;
  for (int64_t n : episodes) total += n;
  if (total == 0) return v;
  policy::Rng unused(0);  // deterministic actions draw nothing
  policy::Action action(env.action_dim());
  const double w = 1.0 / static_cast<double>(total);
  for (size_t k = 0; k < episodes.size(); ++k) {
    for (int64_t i = 0; i < episodes[k]; ++i) {
      policy::Observation obs = env.ResetOn(k, kValidationSeed + static_cast<uint64_t>(i));
      for (;;) {
        agent.ActInto(obs, true, unused, action);
        policy::StepResult r = env.Step(action);
        if (r.terminated || r.truncated) break;
        obs = std::move(r.observation);
      }
      const hybrid::EpisodeInfo& info = env.env().episode_info();
      v.success_rate += w * (info.outcome == hybrid::Outcome::kSuccess);
      v.collision_rate += w * (info.outcome == hybrid::Outcome::kCollision);
      v.timeout_rate += w * (info.outcome == hybrid::Outcome::kTimeout);
      v.safety_violation_rate += w * info.safety_violated;
      v.mean_return += w * info.episode_return;
      v.mean_final_goal_distance += w * info.final_goal_distance_m;
    }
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
    // Logs written before safety_violation_rate existed have 6 numbers and `best`.
    double seventh = 0;
    int best = 0;
    const int read = std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf,%lf,%lf,%lf,%d", &episode,
                                 &v.success_rate, &v.collision_rate, &v.timeout_rate,
                                 &v.mean_return, &v.mean_final_goal_distance, &seventh, &best);
    if (read < 6 || episode > last_episode) break;
    if (read == 8) v.safety_violation_rate = seventh;
    v.episode = episode;
    kept.push_back(v);
  }
  return kept;
}

std::string ValidationRow(const Validation& v, bool best) {
  char row[256];
  std::snprintf(row, sizeof(row), "%lld,%.4f,%.4f,%.4f,%.6g,%.4f,%.4f,%d\n",
                static_cast<long long>(v.episode), v.success_rate, v.collision_rate, v.timeout_rate,
                v.mean_return, v.mean_final_goal_distance, v.safety_violation_rate,
                static_cast<int>(best));
  return row;
}

}  // namespace uavnav::experiments::internal

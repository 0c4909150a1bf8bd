// Making recordings: a scenario's scene, the recording's header, and the per-step recorder that
// Evaluate drives (recording_writer.cpp writes them, recording_reader.cpp reads them).
#include "uavnav/experiments/recording.h"

#include <algorithm>

#include "uavnav/core/build_info.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::experiments {
namespace {

// Samples of a moving obstacle's closed path, and the longest period sampled, seconds.
constexpr int kPathSamples = 64;
constexpr double kMaxSampledPeriodS = 120.0;

}  // namespace

RecordedScene RecordScene(const geometry::Scenario& scenario) {
  RecordedScene scene;
  scene.name = scenario.name();
  scene.bounds_min_m = scenario.bounds_min();
  scene.bounds_max_m = scenario.bounds_max();
  scene.min_altitude_m = scenario.min_altitude();
  scene.start_m = scenario.start();
  scene.goal_m = scenario.goal();
  for (const geometry::Obstacle& o : scenario.obstacles()) {
    RecordedObstacle r;
    r.name = o.name;
    r.shape = o.shape;
    r.rotation = Eigen::Quaterniond(o.rotation).normalized();
    r.dynamic = o.dynamic;
    r.trajectory = geometry::ToString(o.trajectory.params().type);
    r.position_m = o.trajectory.Position(0.0);
    if (o.trajectory.is_dynamic()) {
      r.period_s = o.trajectory.period_s();
      const double span = std::min(r.period_s, kMaxSampledPeriodS);
      for (int k = 0; k < kPathSamples; ++k) {
        r.path_m.push_back(o.trajectory.Position(span * k / kPathSamples));
      }
    }
    scene.obstacles.push_back(std::move(r));
  }
  return scene;
}

Recording MakeRecording(const geometry::Scenario& scenario, const hybrid::EnvConfig& env,
                        const planning::Path& reference) {
  Recording rec;
  rec.uavnav_version = core::VersionString();
  rec.scenario = RecordScene(scenario);
  rec.uav_radius_m = env.uav_radius_m;
  rec.safety_distance_m = env.safety_distance_m;
  rec.success_radius_m = env.success_radius_m;
  rec.reference_path_m = reference;
  return rec;
}

void EpisodeRecorder::Begin(const hybrid::UavNavEnv& env, uint64_t seed) {
  episode_ = EpisodeRecording{};
  episode_.seed = seed;
  // The scene flown: a generator's layout of this seed, or the env's own scenario.
  if (env.scenario_ptr() != scene_source_) {
    scene_source_ = env.scenario_ptr();
    scene_ = std::make_shared<const RecordedScene>(RecordScene(*scene_source_));
  }
  episode_.scene = scene_;
  const auto& obstacles = env.scenario().obstacles();
  for (int i : env.world().active()) {
    if (obstacles[i].dynamic) episode_.moving_obstacles.push_back(i);
  }
  std::sort(episode_.moving_obstacles.begin(), episode_.moving_obstacles.end());
  episode_.steps.reserve(env.config().max_steps + 1);
  Append(env, nullptr);
}

void EpisodeRecorder::Record(const hybrid::UavNavEnv& env,
                             const hybrid::SupervisorDecision* decision) {
  Append(env, decision);
}

void EpisodeRecorder::Append(const hybrid::UavNavEnv& env,
                             const hybrid::SupervisorDecision* decision) {
  RecordedStep s;
  s.time_s = env.time();
  s.position_m = env.position();
  s.velocity_mps = env.velocity();
  s.clearance_m = env.min_clearance();
  if (decision && decision->supervising()) {
    s.trigger = decision->trigger;
    s.maneuver = decision->maneuver;
  }
  s.obstacle_positions_m.reserve(episode_.moving_obstacles.size());
  for (int i : episode_.moving_obstacles)
    s.obstacle_positions_m.push_back(env.world().ObstaclePosition(i));
  episode_.steps.push_back(std::move(s));
}

EpisodeRecording EpisodeRecorder::Finish(const hybrid::UavNavEnv& env) {
  episode_.outcome = env.episode_info().outcome;
  episode_.episode_return = env.episode_info().episode_return;
  EpisodeRecording out = std::move(episode_);
  episode_ = EpisodeRecording{};
  return out;
}

}  // namespace uavnav::experiments

#include "uavnav/ros/flight_log.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include "uavnav/core/config_error.h"
#include "uavnav/hybrid/perceived_state.h"
#include "uavnav/ros/input_checks.h"
#include "uavnav/ros/track_table.h"

namespace uavnav::ros {

experiments::Recording FlightLogToRecording(const FlightLog& log,
                                            std::shared_ptr<const geometry::Scenario> map,
                                            const hybrid::EnvConfig& env, const FrameNames& frames,
                                            const std::string& method, uint64_t seed) {
  const std::string source = "flight log";
  if (log.odometry.empty()) throw core::ConfigError(source, "odometry", "has no message");
  for (size_t k = 0; k < log.odometry.size(); ++k) {
    if (std::string problem = OdometryProblem(log.odometry[k], frames); !problem.empty()) {
      throw core::ConfigError(source, core::IndexKey("odometry", k), problem);
    }
  }
  for (size_t k = 0; k < log.obstacles.size(); ++k) {
    if (std::string problem = SnapshotProblem(log.obstacles[k], frames); !problem.empty()) {
      throw core::ConfigError(source, core::IndexKey("obstacles", k), problem);
    }
  }
  // Never compacted: the obstacle indices stay valid over the whole flight.
  TrackTable table(map, env.uav_radius_m, std::numeric_limits<int>::max());
  std::map<double, const StatusSample*> status;
  for (const StatusSample& s : log.status) status[s.stamp_s] = &s;
  const Eigen::Vector3d goal = log.goal.value_or(map->goal());
  // The flight starts at the first decision the node flew (before it: waiting at the start).
  double first_flown = -std::numeric_limits<double>::infinity();
  for (const StatusSample& s : log.status) {
    if (s.flying) {
      first_flown = s.stamp_s;
      break;
    }
  }
  size_t first = 0;
  while (first + 1 < log.odometry.size() && log.odometry[first].stamp_s < first_flown - 1e-6)
    ++first;
  const double t0 = log.odometry[first].stamp_s;

  struct Step {
    experiments::RecordedStep recorded;
    std::vector<geometry::TrackedObstacle> tracks;
  };
  std::vector<Step> steps;
  hybrid::PerceivedState state;
  const bool moving_only = false;
  size_t next_snapshot = 0;
  bool contact = false;
  for (size_t k = first; k < log.odometry.size(); ++k) {
    const OdometryInput& odometry = log.odometry[k];
    while (next_snapshot < log.obstacles.size() &&
           SnapshotStamp(log.obstacles[next_snapshot]) <= odometry.stamp_s + 1e-9) {
      table.Update(log.obstacles[next_snapshot++]);
    }
    Step step;
    experiments::RecordedStep& r = step.recorded;
    r.time_s = odometry.stamp_s - t0;
    r.position_m = odometry.position;
    r.velocity_mps = MapVelocity(odometry, frames);
    table.TracksAt(odometry.stamp_s, &step.tracks);
    state.position = odometry.position;
    state.map = &table.map();
    state.tracks = step.tracks;
    hybrid::FillNearest(&state, moving_only);
    r.clearance_m = state.min_clearance_m;
    contact |= r.clearance_m <= 0;
    const auto found = status.lower_bound(odometry.stamp_s - 1e-6);
    if (found != status.end() && found->first <= odometry.stamp_s + 1e-6) {
      r.trigger = found->second->trigger;
      r.maneuver = found->second->maneuver;
    }
    steps.push_back(std::move(step));
  }

  // The scene: the map with every shape slot the flight used, start and goal of this flight.
  const geometry::Scenario& scene_map = table.map().scenario();
  experiments::Recording recording = experiments::MakeRecording(scene_map, env, {});
  recording.scenario.start_m = log.odometry[first].position;
  recording.scenario.goal_m = goal;
  std::set<int> moving;
  for (const Step& s : steps) {
    for (const geometry::TrackedObstacle& t : s.tracks) moving.insert(t.obstacle);
  }
  experiments::EpisodeRecording episode;
  episode.method = method;
  episode.seed = seed;
  episode.moving_obstacles.assign(moving.begin(), moving.end());
  // Where each moving obstacle is drawn: where it was last seen, before that where first seen.
  std::map<int, Eigen::Vector3d> last;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    for (const geometry::TrackedObstacle& t : it->tracks) last[t.obstacle] = t.center;
  }
  for (int i : episode.moving_obstacles) {
    recording.scenario.obstacles[i].position_m = last[i];
    if (recording.scenario.obstacles[i].trajectory == "static")
      recording.scenario.obstacles[i].trajectory = "tracked";
  }
  for (Step& s : steps) {
    for (const geometry::TrackedObstacle& t : s.tracks) last[t.obstacle] = t.center;
    for (int i : episode.moving_obstacles) s.recorded.obstacle_positions_m.push_back(last[i]);
    episode.steps.push_back(std::move(s.recorded));
  }
  if (log.outcome) {
    episode.outcome = *log.outcome;
  } else if (contact) {
    episode.outcome = hybrid::Outcome::kCollision;
  } else if ((log.odometry.back().position - goal).norm() < env.success_radius_m) {
    episode.outcome = hybrid::Outcome::kSuccess;
  } else {
    episode.outcome = hybrid::Outcome::kTimeout;
  }
  recording.episodes.push_back(std::move(episode));
  return recording;
}

}  // namespace uavnav::ros

// UavNavEnv's disturbances (DESIGN §12): what the UAV perceives, and how the vehicle responds.
#include <algorithm>
#include <limits>

#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {

void UavNavEnv::ResetDisturbances(uint64_t seed) {
  const DisturbanceConfig& config = config_.disturbances;
  disturbed_ = config.Enabled();
  estimating_ = disturbed_ && config.EstimatesState();
  if (!disturbed_) {
    disturbance_ = DisturbanceProcess();
    wind_on_ = false;
    return;
  }
  disturbance_ = DisturbanceProcess(config, seed);
  const DisturbanceLevel& level = disturbance_.level();
  wind_on_ = !level.mean_wind.isZero() || level.wind_gust_mps > 0.0;
  if (level.obstacle_speed_scale != 1.0) world_.SetObstacleSpeedScale(level.obstacle_speed_scale);
  moving_active_.clear();
  for (int i : world_.active()) {
    if (scenario().obstacles()[i].dynamic) moving_active_.push_back(i);
  }
  UavState start;
  start.position = scenario().start();
  history_.assign(level.latency_steps + 1, start);
  disturbance_.AdvanceTracks(moving_active_, static_cast<int>(scenario().obstacles().size()));
}

VehicleResponse UavNavEnv::Response() const {
  VehicleResponse response;
  const DisturbanceLevel& level = disturbance_.level();
  response.time_constant_s = level.response_time_s;
  response.gain = level.command_gain;
  if (wind_on_) response.wind = disturbance_.wind();
  return response;
}

void UavNavEnv::PerceiveTruth() {
  Perception& seen = perception_;
  seen.estimated = false;
  seen.position = state_.position;
  seen.velocity = ground_velocity();
  seen.ray_origin = state_.position;
  const bool moving = ReadsMovingObstacles();
  const geometry::ObstacleClearance* list = moving ? moving_.data() : nearest_.data();
  seen.num_nearest = moving ? num_moving_ : num_nearest_;
  for (int k = 0; k < seen.num_nearest; ++k) {
    PerceivedObstacle& q = seen.nearest[k];
    q.obstacle = list[k].obstacle;
    q.distance_m = list[k].distance_m;
    q.nearest_point = list[k].nearest_point;
    q.center = world_.ObstaclePosition(q.obstacle);
    q.velocity = world_.ObstacleVelocity(q.obstacle);
  }
  seen.obstacles.clear();
  seen.min_clearance_m = min_clearance_;
}

void UavNavEnv::PerceiveEstimate() {
  const DisturbanceLevel& level = disturbance_.level();
  Perception& seen = perception_;
  // The sensors report the state of `latency` physics steps ago (the start before t = 0).
  const int64_t step = physics_steps_ - std::min<int64_t>(level.latency_steps, physics_steps_);
  const UavState& past = history_[step % static_cast<int64_t>(history_.size())];
  const double t = static_cast<double>(step) * config_.dt;
  seen.estimated = true;
  seen.ray_origin = past.position;
  seen.position = past.position + disturbance_.Noise(level.position_noise_m);
  seen.velocity = past.velocity + disturbance_.Noise(level.velocity_noise_mps);
  seen.obstacles.clear();
  const auto& obstacles = scenario().obstacles();
  for (int i : world_.active()) {
    PerceivedObstacle q;
    q.obstacle = i;
    if (obstacles[i].dynamic) {
      if (disturbance_.Lost(i)) continue;
      q.center = world_.trajectory(i).Position(t) + disturbance_.Noise(level.obstacle_position_noise_m);
      q.velocity = world_.ObstacleVelocityAt(i, t) + disturbance_.Noise(level.obstacle_velocity_noise_mps);
    } else {
      q.center = world_.ObstaclePosition(i);  // the map: exact
      q.velocity.setZero();
    }
    const geometry::ObstacleClearance c = world_.ClearanceToAtCenter(i, seen.position, q.center);
    q.distance_m = c.distance_m;
    q.nearest_point = c.nearest_point;
    seen.obstacles.push_back(q);
  }
  std::stable_sort(seen.obstacles.begin(), seen.obstacles.end(),
                   [](const PerceivedObstacle& a, const PerceivedObstacle& b) {
                     return a.distance_m < b.distance_m;
                   });
  seen.min_clearance_m = seen.obstacles.empty() ? std::numeric_limits<double>::infinity()
                                                : seen.obstacles.front().distance_m;
  const bool moving_only = ReadsMovingObstacles();
  seen.num_nearest = 0;
  for (const PerceivedObstacle& q : seen.obstacles) {
    if (seen.num_nearest == kNearestObstacles) break;
    if (!moving_only || obstacles[q.obstacle].dynamic) seen.nearest[seen.num_nearest++] = q;
  }
  for (double& noise : seen.ray_noise_m) noise = disturbance_.Noise1(level.ray_noise_m);
}

}  // namespace uavnav::hybrid

// UavNavEnv's disturbances (DESIGN §12): what the UAV perceives, and how the vehicle responds.
#include <algorithm>
#include <cmath>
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

const PerceivedState& UavNavEnv::true_perception(double track_range_m) const {
  if (truth_stale_) PerceiveTruth();
  // The observation reads the clearance pass's lists, not the tracks: they are evaluated only
  // as far as a reader asks for.
  if (tracks_stale_ || truth_.tracks_range_m < track_range_m) {
    if (std::isinf(track_range_m)) {
      geometry::TrackAll(world_, &truth_.tracks);
    } else {
      geometry::TrackWithin(world_, state_.position, track_range_m, &truth_.tracks);
    }
    truth_.tracks_range_m = track_range_m;
    tracks_stale_ = false;
  }
  return truth_;
}

const PerceivedState& UavNavEnv::observed_state() const {
  if (estimating_) return perception_;
  if (truth_stale_) PerceiveTruth();
  return truth_;
}

void UavNavEnv::PerceiveTruth() const {
  PerceivedState& seen = truth_;
  seen.time_s = world_.time();
  seen.estimated = false;
  seen.position = state_.position;
  seen.velocity = ground_velocity();
  seen.goal = goal();
  seen.map = &world_;
  seen.num_closest = num_nearest_;
  for (int k = 0; k < num_nearest_; ++k) {
    PerceivedObstacle& q = seen.closest[k];
    q.obstacle = nearest_[k].obstacle;
    q.distance_m = nearest_[k].distance_m;
    q.nearest_point = nearest_[k].nearest_point;
    q.center = world_.ObstaclePosition(q.obstacle);
    q.velocity = world_.ObstacleVelocity(q.obstacle);
  }
  seen.min_clearance_m = min_clearance_;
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
  seen.ray_noise_m.fill(0.0);
  seen.uncertainty = SensingUncertainty{};
  truth_stale_ = false;
}

void UavNavEnv::PerceiveEstimate() {
  const DisturbanceLevel& level = disturbance_.level();
  PerceivedState& seen = perception_;
  // The sensors report the state of `latency` physics steps ago (the start before t = 0).
  const int64_t delay = std::min<int64_t>(level.latency_steps, physics_steps_);
  const int64_t step = physics_steps_ - delay;
  const UavState& past = history_[step % static_cast<int64_t>(history_.size())];
  const double t = static_cast<double>(step) * config_.dt;
  seen.time_s = world_.time();
  seen.estimated = true;
  seen.goal = goal();
  seen.map = &world_;
  seen.ray_origin = past.position;
  seen.position = past.position + disturbance_.Noise(level.position_noise_m);
  seen.velocity = past.velocity + disturbance_.Noise(level.velocity_noise_mps);
  seen.uncertainty.latency_s = static_cast<double>(delay) * config_.dt;
  seen.uncertainty.position_noise_m = level.position_noise_m;
  seen.uncertainty.velocity_noise_mps = level.velocity_noise_mps;
  seen.uncertainty.obstacle_position_noise_m = level.obstacle_position_noise_m;
  seen.uncertainty.obstacle_velocity_noise_mps = level.obstacle_velocity_noise_mps;
  seen.uncertainty.response_time_s = level.response_time_s;
  seen_.clear();
  seen.tracks.clear();
  const auto& obstacles = scenario().obstacles();
  for (int i : world_.active()) {
    PerceivedObstacle q;
    q.obstacle = i;
    if (obstacles[i].dynamic) {
      if (disturbance_.Lost(i)) continue;
      q.center =
          world_.trajectory(i).Position(t) + disturbance_.Noise(level.obstacle_position_noise_m);
      q.velocity =
          world_.ObstacleVelocityAt(i, t) + disturbance_.Noise(level.obstacle_velocity_noise_mps);
      seen.tracks.push_back({i, q.center, q.velocity, seen.uncertainty.latency_s});
    } else {
      q.center = world_.ObstaclePosition(i);  // the map: exact
      q.velocity.setZero();
    }
    const geometry::ObstacleClearance c = world_.ClearanceToAtCenter(i, seen.position, q.center);
    q.distance_m = c.distance_m;
    q.nearest_point = c.nearest_point;
    seen_.push_back(q);
  }
  std::stable_sort(seen_.begin(), seen_.end(),
                   [](const PerceivedObstacle& a, const PerceivedObstacle& b) {
                     return a.distance_m < b.distance_m;
                   });
  seen.min_clearance_m =
      seen_.empty() ? std::numeric_limits<double>::infinity() : seen_.front().distance_m;
  seen.num_closest = 0;
  for (const PerceivedObstacle& q : seen_) {
    if (seen.num_closest == kNearestObstacles) break;
    seen.closest[seen.num_closest++] = q;
  }
  const bool moving_only = ReadsMovingObstacles();
  seen.num_nearest = 0;
  for (const PerceivedObstacle& q : seen_) {
    if (seen.num_nearest == kNearestObstacles) break;
    if (!moving_only || obstacles[q.obstacle].dynamic) seen.nearest[seen.num_nearest++] = q;
  }
  for (double& noise : seen.ray_noise_m) noise = disturbance_.Noise1(level.ray_noise_m);
}

}  // namespace uavnav::hybrid

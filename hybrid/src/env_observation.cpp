// UavNavEnv's observations (the layouts of uav_nav_env.h), from its Perception.
#include <algorithm>
#include <cmath>

#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

float Clip1(double x) { return static_cast<float>(std::clamp(x, -1.0, 1.0)); }

}  // namespace

const std::vector<Eigen::Vector3d>& UavNavEnv::RayDirections() {
  static const std::vector<Eigen::Vector3d> directions = [] {
    constexpr double kPi = 3.14159265358979323846;
    std::vector<Eigen::Vector3d> d;
    for (int k = 0; k < 16; ++k) {
      const double azimuth = k * kPi / 8;
      d.emplace_back(std::cos(azimuth), std::sin(azimuth), 0.0);
    }
    for (const double sign : {1.0, -1.0}) {
      const double elevation = sign * kRayElevationDeg * kPi / 180;
      for (int k = 0; k < 8; ++k) {
        const double azimuth = k * kPi / 4;
        d.emplace_back(std::cos(elevation) * std::cos(azimuth),
                       std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      }
    }
    d.emplace_back(0.0, 0.0, 1.0);
    d.emplace_back(0.0, 0.0, -1.0);
    return d;
  }();
  return directions;
}

policy::Observation UavNavEnv::CurrentObservation() const {
  policy::Observation observation(observation_dim());
  WriteObservation(&observation);
  return observation;
}

void UavNavEnv::UpdateFrame() {
  if (config_.observation != ObservationType::kEgocentric) return;
  const Eigen::Vector3d to_goal = goal() - perception_.position;
  if (to_goal.head<2>().norm() >= 0.5) {
    frame_yaw_ = std::atan2(to_goal.y(), to_goal.x());
    frame_cos_ = std::cos(frame_yaw_);
    frame_sin_ = std::sin(frame_yaw_);
  }
  const std::vector<Eigen::Vector3d>& directions = RayDirections();
  frame_rays_.resize(directions.size());
  for (size_t j = 0; j < directions.size(); ++j) frame_rays_[j] = FrameToWorld(directions[j]);
}

void UavNavEnv::WriteEgocentric(policy::Observation* out) const {
  policy::Observation& o = *out;
  const bool turned = config_.observation == ObservationType::kEgocentric;
  const Eigen::Vector3d v = WorldToFrame(perception_.velocity);
  const Eigen::Vector3d to_goal = WorldToFrame(goal() - perception_.position);
  const double d = to_goal.norm();
  const Eigen::Vector3d direction = d > 1e-9 ? Eigen::Vector3d(to_goal / d) : Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    o[i] = Clip1(v[i] / kObservationSpeedScale);
    o[3 + i] = Clip1(direction[i]);
  }
  o[6] = static_cast<float>(d / (d + 10.0));
  WriteObstacles(7, 16, true, out);  // egocentric_world turns by frame_yaw() = 0, as before
  WriteRays(turned ? frame_rays_ : RayDirections(), 25, out);
}

void UavNavEnv::WriteObservation(policy::Observation* out) const {
  if (config_.observation == ObservationType::kEgocentric ||
      config_.observation == ObservationType::kEgocentricWorld) {
    WriteEgocentric(out);
    return;
  }
  policy::Observation& o = *out;
  const Eigen::Vector3d& p = perception_.position;
  const Eigen::Vector3d& v = perception_.velocity;
  const Eigen::Vector3d scaled_position =
      (p - scenario_->bounds_min()).cwiseProduct(position_scale_);
  for (int i = 0; i < 3; ++i) {
    o[i] = Clip1(scaled_position[i]);
    o[3 + i] = Clip1(v[i] / kObservationSpeedScale);
  }
  if (config_.observation == ObservationType::kPaper15) {
    WriteObstacles(6, -1, false, out);
    return;
  }
  const Eigen::Vector3d to_goal = (goal() - p) * goal_scale_;
  for (int i = 0; i < 3; ++i) o[15 + i] = Clip1(to_goal[i]);
  WriteObstacles(6, 18, false, out);
  if (config_.observation == ObservationType::kRays) WriteRays(RayDirections(), 27, out);
}

void UavNavEnv::WriteObstacles(int vectors_at, int velocities_at, bool turned,
                               policy::Observation* out) const {
  policy::Observation& o = *out;
  const Perception& seen = perception_;
  const double inv_range = 1.0 / config_.sensing_range_m;
  for (int k = 0; k < kNearestObstacles; ++k) {
    // A missing obstacle reads "beyond sensing range" and no relative velocity.
    Eigen::Vector3d vector = Eigen::Vector3d::Ones(), relative = Eigen::Vector3d::Zero();
    if (k < seen.num_nearest) {
      const PerceivedObstacle& q = seen.nearest[k];
      vector = q.nearest_point - seen.position;
      relative = q.velocity - seen.velocity;
      if (turned) {
        vector = WorldToFrame(vector);
        relative = WorldToFrame(relative);
      }
      vector *= inv_range;
      relative /= kObservationSpeedScale;
    }
    for (int i = 0; i < 3; ++i) {
      o[vectors_at + 3 * k + i] = Clip1(vector[i]);
      if (velocities_at >= 0) o[velocities_at + 3 * k + i] = Clip1(relative[i]);
    }
  }
}

void UavNavEnv::WriteRays(const std::vector<Eigen::Vector3d>& directions, int at,
                          policy::Observation* out) const {
  const Eigen::Vector3d& p = perception_.ray_origin;
  const double range = config_.ray_range_m;
  std::array<double, kRayCount> ranges;
  static_rays_.CastMany(p, directions, range, ranges.data());
  for (int j = 0; j < kRayCount; ++j) {
    const double walls = geometry::RayCastBoxInterior(volume_.min, volume_.max, p, directions[j], range);
    double reading = std::min(ranges[j], walls);
    if (perception_.estimated) reading = std::clamp(reading + perception_.ray_noise_m[j], 0.0, range);
    (*out)[at + j] = Clip1(reading / range);
  }
}

}  // namespace uavnav::hybrid

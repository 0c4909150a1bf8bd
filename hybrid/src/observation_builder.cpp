#include "uavnav/hybrid/observation_builder.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace uavnav::hybrid {
namespace {

float Clip1(double x) { return static_cast<float>(std::clamp(x, -1.0, 1.0)); }

}  // namespace

const std::vector<Eigen::Vector3d>& ObservationBuilder::RayDirections() {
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

int ObservationBuilder::Dim(ObservationType type) {
  switch (type) {
    case ObservationType::kPaper15:
      return 15;
    case ObservationType::kExtended27:
      return 27;
    case ObservationType::kRays:
      return 27 + kRayCount;
    case ObservationType::kEgocentric:
    case ObservationType::kEgocentricWorld:
      return 25 + kRayCount;
  }
  return 0;
}

ObservationBuilder::ObservationBuilder(const EnvConfig& config) : config_(config) {}

void ObservationBuilder::Reset(const geometry::World& map, const FlightContext& context) {
  volume_ = context.volume;
  position_origin_ = context.observation_origin;
  position_scale_ = context.observation_size.cwiseInverse();
  goal_scale_ = 1.0 / context.observation_size.maxCoeff();
  // Static obstacles do not move: prepare their ray geometry once per mission.
  if (ReadsRays(config_.observation)) {
    static_rays_ = geometry::RayScene::FromWorld(map, geometry::RayTargets::kStatic);
  }
  frame_ = ActionFrame();
}

void ObservationBuilder::UpdateFrame(const PerceivedState& state) {
  if (config_.observation != ObservationType::kEgocentric) return;
  const Eigen::Vector3d to_goal = state.goal - state.position;
  if (to_goal.head<2>().norm() >= 0.5) frame_ = ActionFrame(std::atan2(to_goal.y(), to_goal.x()));
  const std::vector<Eigen::Vector3d>& directions = RayDirections();
  frame_rays_.resize(directions.size());
  for (size_t j = 0; j < directions.size(); ++j) frame_rays_[j] = frame_.ToWorld(directions[j]);
}

void ObservationBuilder::WriteEgocentric(const PerceivedState& state,
                                         policy::Observation* out) const {
  policy::Observation& o = *out;
  const bool turned = config_.observation == ObservationType::kEgocentric;
  const Eigen::Vector3d v = frame_.FromWorld(state.velocity);
  const Eigen::Vector3d to_goal = frame_.FromWorld(state.goal - state.position);
  const double d = to_goal.norm();
  const Eigen::Vector3d direction =
      d > 1e-9 ? Eigen::Vector3d(to_goal / d) : Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    o[i] = Clip1(v[i] / kSpeedScale);
    o[3 + i] = Clip1(direction[i]);
  }
  o[6] = static_cast<float>(d / (d + 10.0));
  WriteObstacles(state, 7, 16, true, out);  // egocentric_world turns by yaw 0
  WriteRays(state, turned ? frame_rays_ : RayDirections(), 25, out);
}

void ObservationBuilder::Write(const PerceivedState& state, policy::Observation* out) const {
  if (config_.observation == ObservationType::kEgocentric ||
      config_.observation == ObservationType::kEgocentricWorld) {
    WriteEgocentric(state, out);
    return;
  }
  policy::Observation& o = *out;
  const Eigen::Vector3d& p = state.position;
  const Eigen::Vector3d& v = state.velocity;
  const Eigen::Vector3d scaled_position = (p - position_origin_).cwiseProduct(position_scale_);
  for (int i = 0; i < 3; ++i) {
    o[i] = Clip1(scaled_position[i]);
    o[3 + i] = Clip1(v[i] / kSpeedScale);
  }
  if (config_.observation == ObservationType::kPaper15) {
    WriteObstacles(state, 6, -1, false, out);
    return;
  }
  const Eigen::Vector3d to_goal = (state.goal - p) * goal_scale_;
  for (int i = 0; i < 3; ++i) o[15 + i] = Clip1(to_goal[i]);
  WriteObstacles(state, 6, 18, false, out);
  if (config_.observation == ObservationType::kRays) WriteRays(state, RayDirections(), 27, out);
}

void ObservationBuilder::WriteObstacles(const PerceivedState& state, int vectors_at,
                                        int velocities_at, bool turned,
                                        policy::Observation* out) const {
  policy::Observation& o = *out;
  const double inv_range = 1.0 / config_.sensing_range_m;
  for (int k = 0; k < kObservedObstacles; ++k) {
    // A missing obstacle reads "beyond sensing range" and no relative velocity.
    Eigen::Vector3d vector = Eigen::Vector3d::Ones(), relative = Eigen::Vector3d::Zero();
    if (k < state.num_nearest) {
      const PerceivedObstacle& q = state.nearest[k];
      vector = q.nearest_point - state.position;
      relative = q.velocity - state.velocity;
      if (turned) {
        vector = frame_.FromWorld(vector);
        relative = frame_.FromWorld(relative);
      }
      vector *= inv_range;
      relative /= kSpeedScale;
    }
    for (int i = 0; i < 3; ++i) {
      o[vectors_at + 3 * k + i] = Clip1(vector[i]);
      if (velocities_at >= 0) o[velocities_at + 3 * k + i] = Clip1(relative[i]);
    }
  }
}

void ObservationBuilder::WriteRays(const PerceivedState& state,
                                   const std::vector<Eigen::Vector3d>& directions, int at,
                                   policy::Observation* out) const {
  const Eigen::Vector3d& p = state.ray_origin;
  const double range = config_.ray_range_m;
  std::array<double, kRayCount> ranges;
  static_rays_.CastMany(p, directions, range, ranges.data());
  for (int j = 0; j < kRayCount; ++j) {
    const double walls =
        geometry::RayCastBoxInterior(volume_.min, volume_.max, p, directions[j], range);
    double reading = std::min(ranges[j], walls);
    if (state.estimated) reading = std::clamp(reading + state.ray_noise_m[j], 0.0, range);
    (*out)[at + j] = Clip1(reading / range);
  }
}

}  // namespace uavnav::hybrid

#include "uavnav/planning/potential_field.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

void Require(bool ok, const std::string& key, const std::string& rule, double value) {
  if (ok) return;
  std::ostringstream what;
  what << rule << ", got " << value;
  throw geometry::ConfigError("PotentialFieldConfig", key, what.str());
}

/** Makes v satisfy v·n >= -max_closing (n unit) with vz in [vz_min, vz_max], changing v little. */
Eigen::Vector3d LimitClosing(Eigen::Vector3d v, const Eigen::Vector3d& n, double max_closing,
                             double vz_min, double vz_max) {
  const double excess = -max_closing - v.dot(n);
  if (excess <= 0.0) return v;
  Eigen::Vector3d out = v + excess * n;
  if (out.z() >= vz_min && out.z() <= vz_max) return out;
  // The correction would need vertical motion the UAV may not fly: push horizontally instead.
  out = v;
  out.z() = std::clamp(excess * n.z() + v.z(), vz_min, vz_max);
  const Eigen::Vector3d n_h(n.x(), n.y(), 0.0);
  const double excess_h = -max_closing - out.dot(n);
  if (excess_h > 0.0 && n_h.squaredNorm() > 1e-12) out += (excess_h / n_h.squaredNorm()) * n_h;
  return out;
}

}  // namespace

void PotentialFieldConfig::Validate() const {
  limits.Validate("PotentialFieldConfig", "limits");
  Require(std::isfinite(attraction_gain_per_s) && attraction_gain_per_s > 0,
          "attraction_gain_per_s", "must be > 0", attraction_gain_per_s);
  Require(std::isfinite(max_attraction_mps) && max_attraction_mps > 0, "max_attraction_mps",
          "must be > 0", max_attraction_mps);
  Require(std::isfinite(safety_distance_m) && safety_distance_m >= 0, "safety_distance_m",
          "must be >= 0", safety_distance_m);
  Require(std::isfinite(influence_distance_m) && influence_distance_m > 0, "influence_distance_m",
          "must be > 0", influence_distance_m);
  Require(std::isfinite(repulsion_gain_mps) && repulsion_gain_mps >= 0, "repulsion_gain_mps",
          "must be >= 0", repulsion_gain_mps);
  Require(std::isfinite(circulation_gain_mps) && circulation_gain_mps >= 0, "circulation_gain_mps",
          "must be >= 0", circulation_gain_mps);
  Require(std::isfinite(ceiling_above_goal_m) && ceiling_above_goal_m >= 0, "ceiling_above_goal_m",
          "must be >= 0", ceiling_above_goal_m);
  Require(std::isfinite(approach_rate_per_s) && approach_rate_per_s >= 0, "approach_rate_per_s",
          "must be >= 0", approach_rate_per_s);
}

PotentialField::PotentialField(PotentialFieldConfig config) : config_(std::move(config)) {
  config_.Validate();
}

void PotentialField::Reset(const Eigen::Vector3d& /*start*/, const Eigen::Vector3d& goal) {
  goal_ = goal;
}

Eigen::Vector3d PotentialField::Command(double t, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& v, const geometry::World& world) const {
  return Command(t, p, v, world, geometry::TrackAll(world));
}

Eigen::Vector3d PotentialField::Command(double /*t*/, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& /*v*/,
                                        const geometry::World& map,
                                        const std::vector<geometry::TrackedObstacle>& tracks) const {
  const geometry::World& world = map;
  const PotentialFieldConfig& c = config_;
  if (!p.allFinite()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d to_goal = goal_ - p;
  const double goal_distance = to_goal.norm();
  const Eigen::Vector3d goal_dir =
      goal_distance > 1e-9 ? Eigen::Vector3d(to_goal / goal_distance) : Eigen::Vector3d::Zero();
  Eigen::Vector3d command =
      std::min(c.attraction_gain_per_s * goal_distance, c.max_attraction_mps) * goal_dir;

  struct Influence {
    Eigen::Vector3d normal;
    double margin_m;
  };
  // The map's static obstacles, then the tracks (World::Clearances' order when every moving
  // obstacle is tracked).
  std::vector<geometry::ObstacleClearance> clearances;
  std::vector<Eigen::Vector3d> centers;
  const auto& obstacles = map.scenario().obstacles();
  for (int i : map.active()) {
    if (obstacles[i].dynamic) continue;
    clearances.push_back(map.ClearanceTo(i, p));
    centers.push_back(map.ObstaclePosition(i));
  }
  for (const geometry::TrackedObstacle& track : tracks) {
    clearances.push_back(map.ClearanceToAtCenter(track.obstacle, p, track.center));
    centers.push_back(track.center);
  }
  std::vector<Influence> influences;
  for (size_t n = 0; n < clearances.size(); ++n) {
    const geometry::ObstacleClearance& oc = clearances[n];
    const double margin = oc.distance_m - c.safety_distance_m;
    // Outward normal: from the nearest surface point to the UAV centre, unless the centre is
    // inside the obstacle, where that direction flips; then away from the obstacle's centre.
    Eigen::Vector3d normal = p - oc.nearest_point;
    if (oc.distance_m + world.uav_radius() <= 1e-6 || normal.norm() < 1e-9) {
      normal = p - centers[n];
    }
    if (normal.norm() < 1e-9) normal = Eigen::Vector3d::UnitZ();
    normal.normalize();
    // Every obstacle limits the closing speed (a limit that only started at the influence
    // distance would jump from none to rate × influence, more than the UAV can brake).
    influences.push_back({normal, margin});
    if (margin >= c.influence_distance_m) continue;

    // Weight 0 at the edge of influence, 1 at zero margin, up to 4 inside the safety distance.
    const double w =
        std::min(4.0, std::pow((c.influence_distance_m - margin) / c.influence_distance_m, 2.0));
    command += c.repulsion_gain_mps * w * normal;

    // Circulate only around obstacles that stand between the UAV and the goal.
    const double facing = -goal_dir.dot(normal);
    if (facing > 0.0) {
      Eigen::Vector3d tangent = goal_dir - goal_dir.dot(normal) * normal;
      if (tangent.norm() < 0.2) {
        // Head-on: go around horizontally, to the obstacle's left as seen from the UAV.
        tangent = Eigen::Vector3d::UnitZ().cross(normal);
        if (tangent.norm() < 1e-6) tangent = Eigen::Vector3d::UnitZ().cross(goal_dir);
        if (tangent.norm() < 1e-6) tangent = Eigen::Vector3d::UnitX();
      }
      command += c.circulation_gain_mps * w * facing * tangent.normalized();
    }
  }

  // No descent, and no climb past the ceiling: clamp the vertical part first, then meet each
  // closing limit inside that range.
  const double ceiling = goal_.z() + c.ceiling_above_goal_m;
  const double vz_min = c.limits.min_vertical_speed_mps;
  const double vz_max = std::clamp(ceiling - p.z(), 0.0, c.limits.max_vertical_speed_mps);
  command.z() = std::clamp(command.z(), vz_min, vz_max);
  if (c.approach_rate_per_s > 0.0) {
    // Cyclic projections onto the closing limits (each a half-space of velocities that
    // contains zero), then, should two limits still conflict, shrink towards zero until all hold.
    for (int pass = 0; pass < 8; ++pass) {
      for (const Influence& in : influences) {
        command = LimitClosing(command, in.normal,
                               c.approach_rate_per_s * std::max(0.0, in.margin_m), vz_min, vz_max);
      }
    }
    double scale = 1.0;
    for (const Influence& in : influences) {
      const double closing = -command.dot(in.normal);
      const double allowed = c.approach_rate_per_s * std::max(0.0, in.margin_m);
      if (closing > allowed) scale = std::min(scale, allowed / closing);
    }
    command *= scale;
  }
  return c.limits.Apply(command);
}

}  // namespace uavnav::planning

#include "uavnav/hybrid/perceived_state.h"

#include <algorithm>
#include <cmath>

namespace uavnav::hybrid {
namespace {

// Inserts c into the ascending list[0..*n) of at most k entries (after equal ones: ties keep
// their arrival order).
template <typename Entry>
void InsertAscending(const Entry& c, Entry* list, int* n, int k) {
  int at = *n;
  while (at > 0 && c.distance_m < list[at - 1].distance_m) --at;
  if (at >= k) return;
  const int last = std::min(*n, k - 1);
  for (int j = last; j > at; --j) list[j] = list[j - 1];
  list[at] = c;
  *n = std::min(*n + 1, k);
}

}  // namespace

FlightContext FlightContext::For(const EnvConfig& config, const geometry::Scenario& area) {
  config.Validate("FlightContext config");
  FlightContext context;
  context.config = config;
  context.volume.min = area.bounds_min();
  context.volume.max = area.bounds_max();
  context.volume.min.z() = std::max(context.volume.min.z(), area.min_altitude());
  context.policy_limits = KinematicLimits::Policy(config);
  context.emergency_limits = KinematicLimits::Emergency(config);
  context.observation_origin = area.bounds_min();
  context.observation_size = area.bounds_max() - area.bounds_min();
  return context;
}

ActionFrame::ActionFrame(double yaw_rad)
    : yaw_(yaw_rad), cos_(std::cos(yaw_rad)), sin_(std::sin(yaw_rad)) {}

void FillNearest(PerceivedState* state, bool moving_only) {
  PerceivedState& s = *state;
  const geometry::World& map = *s.map;
  const auto& obstacles = map.scenario().obstacles();
  s.num_closest = 0;
  s.num_nearest = 0;
  const auto consider = [&](const geometry::ObstacleClearance& c, const Eigen::Vector3d& center,
                            const Eigen::Vector3d& velocity, bool moving) {
    PerceivedObstacle q;
    q.obstacle = c.obstacle;
    q.distance_m = c.distance_m;
    q.nearest_point = c.nearest_point;
    q.center = center;
    q.velocity = velocity;
    InsertAscending(q, s.closest.data(), &s.num_closest, kObservedObstacles);
    if (moving_only && !moving) return;
    InsertAscending(q, s.nearest.data(), &s.num_nearest, kObservedObstacles);
  };
  for (int i : map.active()) {
    if (obstacles[i].dynamic) continue;
    consider(map.ClearanceTo(i, s.position), map.ObstaclePosition(i), Eigen::Vector3d::Zero(),
             false);
  }
  for (const geometry::TrackedObstacle& t : s.tracks) {
    consider(map.ClearanceToAtCenter(t.obstacle, s.position, t.center), t.center, t.velocity, true);
  }
  s.min_clearance_m =
      s.num_closest > 0 ? s.closest[0].distance_m : std::numeric_limits<double>::infinity();
}

}  // namespace uavnav::hybrid

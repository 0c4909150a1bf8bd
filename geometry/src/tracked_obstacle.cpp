#include "uavnav/geometry/tracked_obstacle.h"

#include "uavnav/geometry/world.h"

namespace uavnav::geometry {

std::vector<TrackedObstacle> TrackAll(const World& world) {
  std::vector<TrackedObstacle> tracks;
  TrackAll(world, &tracks);
  return tracks;
}

void TrackAll(const World& world, std::vector<TrackedObstacle>* out) {
  out->clear();
  const auto& obstacles = world.scenario().obstacles();
  for (int i : world.active()) {
    if (!obstacles[i].dynamic) continue;
    out->push_back({i, world.ObstaclePosition(i), world.ObstacleVelocity(i), 0.0});
  }
}

void TrackWithin(const World& world, const Eigen::Vector3d& p, double range_m,
                 std::vector<TrackedObstacle>* out) {
  out->clear();
  const auto& obstacles = world.scenario().obstacles();
  world.ForEachWithin(p, range_m, 0.0, [&](int i) {
    if (obstacles[i].dynamic) {
      out->push_back({i, world.ObstaclePosition(i), world.ObstacleVelocity(i), 0.0});
    }
    return true;
  });
}

}  // namespace uavnav::geometry

#pragma once
// Internal: what both of the supervisor's views (safety_supervisor.cpp, the truth;
// safety_supervisor_estimate.cpp, the estimate) share.

#include <Eigen/Core>

#include "uavnav/hybrid/kinematics.h"
#include "uavnav/hybrid/safety_supervisor.h"

namespace uavnav::hybrid::internal {

// The maneuvers in the order they are tried (and reported in predicted_clearance).
inline constexpr Maneuver kManeuvers[kNumManeuvers] = {Maneuver::kLeftTurn, Maneuver::kRightTurn,
                                                       Maneuver::kDive, Maneuver::kTilt,
                                                       Maneuver::kClimb};

// Whether p lies in the flight volume (faces included).
inline bool Inside(const FlightVolume& volume, const Eigen::Vector3d& p) {
  return (p.array() >= volume.min.array()).all() && (p.array() <= volume.max.array()).all();
}

}  // namespace uavnav::hybrid::internal

namespace uavnav::hybrid {

template <typename Visit>
void SafetySupervisor::ForEachKnown(const PerceivedState& state, Visit visit) {
  const geometry::World& map = *state.map;
  const auto& obstacles = map.scenario().obstacles();
  for (int i : map.active()) {
    if (obstacles[i].dynamic) continue;
    visit(Known{i, map.ObstaclePosition(i), Eigen::Vector3d::Zero()});
  }
  for (const geometry::TrackedObstacle& t : state.tracks) {
    visit(Known{t.obstacle, t.center, t.velocity});
  }
}

template <typename Visit>
void SafetySupervisor::ForEachKnownNear(const PerceivedState& state, const Eigen::Vector3d& p,
                                        double range_m, Visit visit) {
  const geometry::World& map = *state.map;
  // A static obstacle's SweepLowerBound is its ClearanceLowerBound at its centre.
  map.ForEachWithin(
      p, range_m, 0.0,
      [&](int i) {
        visit(Known{i, map.ObstaclePosition(i), Eigen::Vector3d::Zero()});
        return true;
      },
      /*static_only=*/true);
  for (const geometry::TrackedObstacle& t : state.tracks) {
    visit(Known{t.obstacle, t.center, t.velocity});
  }
}

}  // namespace uavnav::hybrid

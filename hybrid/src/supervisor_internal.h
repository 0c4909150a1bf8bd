#pragma once
// Internal: what both of the supervisor's views (safety_supervisor.cpp, the truth;
// safety_supervisor_estimate.cpp, the estimate) share.

#include <Eigen/Core>
#include <array>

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

// The maneuver to fly, from each maneuver's predicted minimum clearance and whether its
// predicted path leaves the flight volume: the first largest clearance among the maneuvers
// that stay inside; but when none of those keeps a positive clearance, the first largest of
// those that leave if it is larger still (its path is clamped to the volume, as the vehicle's
// is: it slides along the floor or the bounds). With every maneuver leaving, the first largest.
// The preference for the volume does not fly into a collision the prediction sees when a
// maneuver along the floor is predicted to miss it (a UAV on the floor under a descending
// obstacle: every maneuver but climb points down, and climb meets it).
inline int ChooseManeuverFrom(const std::array<double, kNumManeuvers>& clearance,
                              const std::array<bool, kNumManeuvers>& leaves) {
  int best_inside = -1, best_leaving = -1;
  for (int k = 0; k < kNumManeuvers; ++k) {
    int& best = leaves[k] ? best_leaving : best_inside;
    if (best < 0 || clearance[k] > clearance[best]) best = k;
  }
  if (best_inside < 0) return best_leaving;
  if (best_leaving < 0 || clearance[best_inside] > 0) return best_inside;
  return clearance[best_leaving] > clearance[best_inside] ? best_leaving : best_inside;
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

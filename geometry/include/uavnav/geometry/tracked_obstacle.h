#pragma once
/**
 * @file
 * A moving obstacle as a UAV's tracker reports it: what the flight stack, the planners and the
 * supervisor know of it instead of its trajectory.
 */

#include <Eigen/Core>
#include <vector>

namespace uavnav::geometry {

class World;

/**
 * One tracked moving obstacle. Its shape (and fixed orientation) is the map's obstacle
 * `obstacle` (Scenario::obstacles()[obstacle]); only its centre and velocity come from the
 * tracker. In the simulator these are the truth, or with sensing disturbances the estimate; on a
 * vehicle they come from a perception pipeline (the ROS node's `obstacles` topic).
 */
struct TrackedObstacle {
  /** Index into the map's Scenario::obstacles(): the shape of the tracked obstacle. */
  int obstacle = -1;
  /** Centre at the time of the perceived state, world frame, metres. */
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /** Centre velocity, world frame, m/s. */
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  /** Seconds since the track was last measured (0: measured now). */
  double age_s = 0.0;
};

/**
 * Every active moving obstacle of `world` (Obstacle::dynamic) tracked exactly at its current
 * time, in active() order: the truth as a track list (age 0), e.g. for a perfect sensor.
 */
std::vector<TrackedObstacle> TrackAll(const World& world);

/** TrackAll into `out` (cleared first; its capacity is reused). */
void TrackAll(const World& world, std::vector<TrackedObstacle>* out);

/**
 * TrackAll's entries for the moving obstacles that can come within range_m of a UAV at p: those
 * with World::SweepLowerBound(i, p, 0) < range_m (every other one keeps clearance ≥ range_m
 * wherever its trajectory puts it), in active() order, into `out` (cleared first). Found
 * through the World's spatial index (World::ForEachWithin), so its cost follows the obstacles
 * near p rather than their number: a perfect sensor of range range_m, for readers that need
 * nothing farther.
 */
void TrackWithin(const World& world, const Eigen::Vector3d& p, double range_m,
                 std::vector<TrackedObstacle>* out);

}  // namespace uavnav::geometry

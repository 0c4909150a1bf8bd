#pragma once
/**
 * @file
 * The artificial potential field baseline controller (DESIGN §5).
 */

#include <Eigen/Core>

#include "uavnav/geometry/tracked_obstacle.h"
#include "uavnav/geometry/world.h"
#include "uavnav/planning/velocity_limits.h"

namespace uavnav::planning {

/**
 * Gains of the potential field. Clearances are the World's (UAV sphere surface to obstacle
 * surface); the "margin" of an obstacle is its clearance minus safety_distance_m.
 */
struct PotentialFieldConfig {
  /** Command limits (default: the policy's, no descent). */
  VelocityLimits limits;
  /** Attraction: v = gain × (goal − p), m/s per metre of distance. */
  double attraction_gain_per_s = 1.0;
  /** Largest attraction speed, m/s (the limits clip the sum afterwards). */
  double max_attraction_mps = 2.0;
  /** Clearance the field tries to keep, metres (DESIGN §3's safety distance). */
  double safety_distance_m = 2.0;
  /** Obstacles with margin below this repel, metres (> 0). */
  double influence_distance_m = 4.0;
  /** Repulsion speed away from an obstacle at zero margin, m/s; grows quadratically inside. */
  double repulsion_gain_mps = 1.5;
  /**
   * Speed of the circulation around an obstacle that stands between the UAV and the goal, at
   * zero margin, m/s: it slides the UAV around instead of stalling in the potential's minimum.
   */
  double circulation_gain_mps = 2.0;
  /**
   * Closing-speed limit towards each obstacle in influence: at most rate × margin, 1/s
   * (0 disables). Keep rate × top speed below the UAV's acceleration (4 m/s² / 2.1 m/s ≈ 1.9)
   * so the UAV can actually brake as fast as the limit shrinks.
   */
  double approach_rate_per_s = 1.0;
  /**
   * Ceiling above the goal's altitude, metres (>= 0). A climb cannot be undone, so repulsion
   * and circulation may not lift the UAV above goal z + this; the climb rate is eased towards
   * the ceiling at 1/s per metre.
   */
  double ceiling_above_goal_m = 0.5;

  /** @throws geometry::ConfigError("PotentialFieldConfig", field, ...) for a bad field. */
  void Validate() const;
};

/**
 * Artificial potential field: attraction to the goal plus, for each active obstacle whose
 * margin (clearance − safety distance) is below the influence distance, repulsion along the
 * outward normal at the obstacle's nearest point (FCL, via World) and a circulation along the
 * obstacle's surface towards the goal side. Each obstacle in influence also caps the speed at
 * which the UAV may close in on it (approach_rate × margin), so the margin decays at most
 * exponentially instead of being crossed.
 *
 * The UAV may not descend (limits.min_vertical_speed_mps = 0 by default), so a climb cannot be
 * undone: the vertical command is kept between min_vertical_speed and a rate that stops at a
 * ceiling just above the goal's altitude; a closing limit that would need vertical motion
 * outside that range is met by horizontal motion; the circulation goes around horizontally when
 * the obstacle is straight ahead. Obstacles are seen at their current positions only (no velocity).
 * Stateless apart from the goal: Command() is const and thread-safe.
 */
class PotentialField {
 public:
  /** @throws geometry::ConfigError for a bad config. */
  explicit PotentialField(PotentialFieldConfig config = {});

  /** Starts an episode: sets the goal (the start is unused). */
  void Reset(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

  /**
   * Velocity command (m/s, within config().limits) for a UAV at position p (metres) with
   * velocity v (unused; accepted for a uniform controller signature) at time t (seconds,
   * unused: `world` must already be at time t).
   */
  Eigen::Vector3d Command(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                          const geometry::World& world) const;
  /**
   * The same seeing the static obstacles of `map` (its active ones that do not move, in
   * active() order) and the moving obstacles only as `tracks` (in their order): the flight
   * stack's view. With every active moving obstacle tracked exactly in active() order
   * (geometry::TrackAll) it is the command above, bit for bit.
   */
  Eigen::Vector3d Command(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                          const geometry::World& map,
                          const std::vector<geometry::TrackedObstacle>& tracks) const;

  /** The validated configuration. */
  const PotentialFieldConfig& config() const { return config_; }
  /** The goal of the current episode (set by Reset), metres. */
  const Eigen::Vector3d& goal() const { return goal_; }

 private:
  PotentialFieldConfig config_;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
};

}  // namespace uavnav::planning

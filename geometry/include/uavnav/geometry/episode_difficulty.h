#pragma once
/**
 * @file
 * Per-episode difficulty measures (DESIGN §14): how crowded, blocked, long-winded and fast an
 * episode is, from its world at the start (the layout flown, the active obstacles with this
 * episode's phases and speed scale), the same for every method that flies it.
 *
 * - obstacles_per_100m: active obstacles near the straight start–goal segment per 100 m of
 *   it. A static obstacle counts when its surface comes within near_line_m of the segment; a
 *   moving one when, over one period (sampled), its centre comes within near_line_m plus its
 *   shape's bounding radius (a sphere: exactly its surface; a box or cylinder may count a
 *   little early).
 * - blocked_fraction: the fraction of the segment where the UAV sphere (radius uav_radius_m)
 *   would touch a static obstacle, i.e. the segment's points within uav_radius_m of a static
 *   obstacle's surface (contact, not the safety distance). Each obstacle is convex, so its
 *   blocked points form one interval, found by a golden-section search for the closest point
 *   and bisection for the two ends (to 1e-9 of the segment); the union over obstacles is
 *   taken.
 * - reference_over_straight: the reference path's length over the segment's (NaN when no
 *   reference is known; the evaluation fills it in once the layout's reference is planned).
 * - speed_over_uav: the fastest active moving obstacle's peak centre speed (PeakSpeed over
 *   its period) over the UAV's horizontal speed limit (0 without moving obstacles).
 */

#include <limits>

#include "uavnav/geometry/world.h"

namespace uavnav::geometry {

/** What the difficulty measures are taken with (from the env the episode is flown in). */
struct DifficultySettings {
  /** UAV sphere radius for blocked_fraction, metres (> 0). */
  double uav_radius_m = 0.3;
  /** The UAV's horizontal speed limit for speed_over_uav, m/s (> 0). */
  double uav_speed_limit_mps = 1.5;
  /** An obstacle this close to the segment counts in obstacles_per_100m, metres (>= 0). */
  double near_line_m = 5.0;
  /** Samples over a moving obstacle's period for obstacles_per_100m (>= 16). */
  int samples_per_period = 1000;

  /** @throws ConfigError("difficulty", "<field>", ...) for a value out of range. */
  void Validate() const;
};

/** The difficulty of one episode (see the file comment). */
struct EpisodeDifficulty {
  /** Length of the straight start–goal segment, metres. */
  double straight_line_m = 0.0;
  /** Active obstacles near the segment per 100 m of it (NaN for a zero-length segment). */
  double obstacles_per_100m = 0.0;
  /** Reference path length / straight_line_m (NaN when unknown). */
  double reference_over_straight = std::numeric_limits<double>::quiet_NaN();
  /** Fraction of the segment within uav_radius_m of a static obstacle, in [0, 1]. */
  double blocked_fraction = 0.0;
  /** Fastest active moving obstacle's peak speed / the UAV's horizontal speed limit. */
  double speed_over_uav = 0.0;
};

/**
 * The difficulty of the episode `world` is set to (World::SetEpisode done; its time is not
 * used), with reference_over_straight from `reference_length_m` (<= 0 or NaN: unknown).
 * @throws ConfigError for bad settings.
 */
EpisodeDifficulty MeasureDifficulty(const World& world, const DifficultySettings& settings,
                                    double reference_length_m = 0.0);

/** reference_length_m / straight_line_m, or NaN when either is not > 0. */
double ReferenceOverStraight(double reference_length_m, double straight_line_m);

/**
 * The fraction of the segment [a, b] whose points lie within `inflation_m` of a static
 * obstacle's surface among `obstacles` (moving ones are skipped), in [0, 1]; 0 for a segment
 * of zero length.
 */
double BlockedFraction(const std::vector<Obstacle>& obstacles, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double inflation_m);

}  // namespace uavnav::geometry

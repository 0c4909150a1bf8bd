#pragma once
/**
 * @file
 * The obstacles at a time t, and exact clearance queries for the UAV sphere.
 */

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {

/** Clearance from the UAV sphere to one obstacle. */
struct ObstacleClearance {
  /** Index into Scenario::obstacles(). */
  int obstacle = -1;
  /**
   * Surface-to-surface distance, metres; negative penetration depth when they overlap.
   */
  double distance_m = 0.0;
  /** Nearest point on the obstacle's surface, world frame. */
  Eigen::Vector3d nearest_point = Eigen::Vector3d::Zero();
};

/**
 * The time-dependent state of a scenario: which obstacles are active, their phases, the current
 * time, and FCL geometry for exact clearance queries against a UAV sphere of fixed radius.
 *
 * Separated pairs are answered by `fcl::distance` (closed forms for sphere–sphere/box/cylinder,
 * NOTES.md). FCL reports every overlap (and exact touching) as -1 without a depth, so overlaps
 * are answered by the shapes' analytic signed distance. Const methods are thread-safe.
 *
 * Culling: NearestK and MinClearance(At) compute exact clearances only for obstacles that can
 * be among the answer. Each obstacle has a lower bound, made tighter only while it can still
 * matter: from the sphere holding its whole motion (SweepLowerBound, no trajectory evaluated),
 * then the cheap bound at its centre (ClearanceLowerBound: the signed distance to its bounding
 * sphere about the centre and to its world-frame bounding box, both convex supersets of the
 * shape), then the analytic distance (TightClearanceLowerBound); each less the UAV radius and
 * 1 µm of slack for rounding. Obstacles are visited smallest bound first and one whose bound
 * exceeds the k-th clearance found so far is skipped. Answers are bit-identical to computing
 * every clearance (set_exhaustive(true), kept for tests and benchmarks), ties included
 * (active() order).
 *
 * Obstacles whose trajectory is static are posed once at construction. A moving obstacle's
 * bound starts from the sphere containing its whole motion (Trajectory::SweepRadius), so that
 * the culled queries evaluate the trajectories only of obstacles that can matter. The FCL
 * shapes are built once per Scenario and shared by every World on it (and their copies): they
 * are immutable.
 */
class World {
 public:
  /**
   * @param scenario the obstacles; shared, never modified.
   * @param uav_radius_m radius of the UAV sphere (0 for a point query), metres.
   * @throws ConfigError if uav_radius_m is negative or not finite.
   * Starts with every obstacle active at the file's phases, t = 0.
   */
  World(std::shared_ptr<const Scenario> scenario, double uav_radius_m);
  ~World();
  /** An independent copy at the same time and episode (the FCL shapes, immutable, are shared). */
  World(const World&);
  /** Copy assignment, as the copy constructor. */
  World& operator=(const World&);
  /** Moves the state; the moved-from World may only be assigned or destroyed. */
  World(World&&) noexcept;
  /** Move assignment, as the move constructor. */
  World& operator=(World&&) noexcept;

  /**
   * Activates the sample's dynamic subset with its phases and sets t = 0.
   * @throws ConfigError when the sample does not fit this scenario (phase count, indices), or
   *   carries a layout other than this World's scenario.
   */
  void SetEpisode(const EpisodeSample& sample);
  /**
   * Moves every active obstacle to time t (seconds). A moving obstacle's centre is evaluated
   * from its trajectory by each query that needs it (the same value every time).
   */
  void SetTime(double t);
  /**
   * Until the next SetEpisode, the dynamic obstacles fly their trajectories `scale` times as
   * fast (Trajectory::WithSpeedScale; scale > 0), positions and velocities alike.
   * @throws ConfigError when scale is not a finite number > 0.
   */
  void SetObstacleSpeedScale(double scale);
  /** Centre velocity of obstacle i at time t, m/s. */
  Eigen::Vector3d ObstacleVelocityAt(int i, double t) const {
    return trajectories_.at(i).Velocity(t);
  }

  /** The current time t, seconds. */
  double time() const { return time_; }
  /** Radius of the UAV sphere, metres. */
  double uav_radius() const { return uav_radius_; }
  /** The scenario it was built on. */
  const Scenario& scenario() const { return *scenario_; }
  /** The same scenario, shared. */
  const std::shared_ptr<const Scenario>& scenario_ptr() const { return scenario_; }
  /** Indices (into Scenario::obstacles()) of the active obstacles: static first. */
  const std::vector<int>& active() const { return active_; }
  /** The trajectory of obstacle i with this episode's phase. */
  const Trajectory& trajectory(int i) const { return trajectories_[i]; }

  /**
   * An upper bound on the centre speed of every active obstacle, m/s (the largest
   * Trajectory::SpeedBound, times SetObstacleSpeedScale's factor; 0 when none moves): no
   * centre moves farther than this times dt in dt, nor does a constant-velocity extrapolation
   * over dt.
   */
  double max_speed_bound() const { return max_speed_bound_; }

  /** Centre of obstacle i at the current time. */
  Eigen::Vector3d ObstaclePosition(int i) const;
  /** Centre velocity of obstacle i at the current time, m/s. */
  Eigen::Vector3d ObstacleVelocity(int i) const;

  /** Clearance from the UAV sphere at p to obstacle i at the current time. */
  ObstacleClearance ClearanceTo(int i, const Eigen::Vector3d& p) const;
  /** The same with obstacle i at time t (its trajectory), e.g. for prediction. */
  ObstacleClearance ClearanceToAt(int i, const Eigen::Vector3d& p, double t) const;
  /** The same with obstacle i's centre placed at `center` (its orientation kept). */
  ObstacleClearance ClearanceToAtCenter(int i, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& center) const;

  /** Clearances to all active obstacles at the current time, in active() order. */
  void Clearances(const Eigen::Vector3d& p, std::vector<ObstacleClearance>* out) const;
  /** Smallest clearance to an active obstacle at the current time (+inf if none). */
  double MinClearance(const Eigen::Vector3d& p) const;
  /** Smallest clearance to an active obstacle at time t. */
  double MinClearanceAt(const Eigen::Vector3d& p, double t) const;
  /**
   * The k active obstacles of smallest clearance, ascending (ties in active() order), written
   * to out[0..n); returns n = min(k, active count).
   */
  int NearestK(const Eigen::Vector3d& p, int k, ObstacleClearance* out) const;
  /**
   * NearestK over the active obstacles into all[0..*num_all) and, from the same clearances,
   * over the active moving ones (Obstacle::dynamic) into moving[0..*num_moving); each list
   * ascending (ties in active() order) with at most k entries.
   */
  void NearestK(const Eigen::Vector3d& p, int k, ObstacleClearance* all, int* num_all,
                ObstacleClearance* moving, int* num_moving) const;

  /**
   * A lower bound on ClearanceToAtCenter(i, p, center).distance_m, metres, at a small fraction
   * of its cost: the larger signed distance from p to the sphere about the centre that bounds
   * the shape and to the shape's world-frame bounding box, less the UAV radius and 1 µm.
   */
  double ClearanceLowerBound(int i, const Eigen::Vector3d& p, const Eigen::Vector3d& center) const;
  /**
   * A lower bound on ClearanceToAtCenter(i, p, center).distance_m as tight as it: the analytic
   * signed distance to the shape (SignedDistanceToShape's) less the UAV radius and 1 µm, which
   * FCL's closed forms match to ≈ 4e-14 m. A few times ClearanceLowerBound's cost for a box or
   * cylinder (a rotation, no FCL call); the same for a sphere.
   */
  double TightClearanceLowerBound(int i, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& center) const;
  /**
   * An upper bound on ClearanceToAtCenter(i, p, center).distance_m, metres: the distance from
   * p to the centre less the radius of a sphere about the centre inside the shape, less the
   * UAV radius, plus 1 µm.
   */
  double ClearanceUpperBound(int i, const Eigen::Vector3d& p, const Eigen::Vector3d& center) const;

  /**
   * A lower bound on the clearance from p to obstacle i wherever its trajectory can put it,
   * metres: centred at Position(t) + s·Velocity(t) for any time t and any 0 ≤ s ≤
   * extrapolation_s (0: anywhere on its path; dt: a constant-velocity prediction dt ahead).
   * Needs no trajectory evaluation: the sweep sphere (Trajectory::SweepRadius) grown by
   * extrapolation_s · Trajectory::SpeedBound (times SetObstacleSpeedScale's factor), then as
   * ClearanceLowerBound. For an obstacle that
   * does not move, ClearanceLowerBound at its centre.
   */
  double SweepLowerBound(int i, const Eigen::Vector3d& p, double extrapolation_s) const;

  /**
   * For tests and benchmarks: with `on`, NearestK and MinClearance(At) compute the exact
   * clearance to every active obstacle (no culling), as before culling existed. The answers
   * are the same either way. Copies keep the setting; off by default.
   */
  void set_exhaustive(bool on) { exhaustive_ = on; }
  /** Whether queries compute every exact clearance (set_exhaustive). */
  bool exhaustive() const { return exhaustive_; }

 private:
  struct Impl;
  // One FCL query against obstacle i centred at `center` with that pose (fcl::Transform3d).
  ObstacleClearance Query(int i, const Eigen::Vector3d& p, const Eigen::Vector3d& center,
                          const Eigen::Isometry3d& pose) const;

  // Visits the active obstacles in ascending lower bound (a moving one's first from its sweep,
  // then from its centre at time_) and computes the exact clearance of those that can enter
  // `all` (or, with `moving`, the moving list); the lists as NearestK's.
  // Moving obstacles at time t.
  void CulledNearestK(const Eigen::Vector3d& p, double t, int k, ObstacleClearance* all,
                      int* num_all, ObstacleClearance* moving, int* num_moving) const;

  std::shared_ptr<const Scenario> scenario_;
  double uav_radius_ = 0.0;
  double time_ = 0.0;
  bool exhaustive_ = false;
  double speed_scale_ = 1.0;      // SetObstacleSpeedScale's factors since SetEpisode
  double max_speed_bound_ = 0.0;  // over the active obstacles, speed_scale_ applied
  std::vector<int> active_;
  std::vector<int> rank_;                    // per obstacle: position in active_, else -1
  std::vector<char> posed_;                  // per obstacle: does not move, centre and pose kept
  std::vector<Trajectory> trajectories_;     // per obstacle, with this episode's phase
  std::vector<Eigen::Vector3d> centers_;     // per obstacle that does not move
  std::unique_ptr<Impl> impl_;               // FCL geometry
};

/**
 * Analytic signed distance from point p (world frame) to the surface of obstacle `obstacle`
 * centred at `center`: negative inside. Writes the nearest surface point. Used where FCL has
 * no depth; also a reference for tests.
 */
double SignedDistanceToShape(const Obstacle& obstacle, const Eigen::Vector3d& center,
                             const Eigen::Vector3d& p, Eigen::Vector3d* nearest_surface_point);

}  // namespace uavnav::geometry

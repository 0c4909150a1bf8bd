#pragma once
/**
 * @file
 * The obstacles at a time t, and exact clearance queries for the UAV sphere.
 */

#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "uavnav/geometry/aabb_tree.h"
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
 * Whether Worlds built from now on use the spatial index (World::set_indexed's initial value):
 * true, unless the environment variable UAVNAV_SPATIAL_INDEX was "0" or "off" when first asked
 * or SetSpatialIndexDefault changed it. For tests and benchmarks that compare the two paths
 * through code that builds its own Worlds (an env, a planner); the answers are the same.
 */
bool SpatialIndexDefault();
/** Sets SpatialIndexDefault() for Worlds built from now on (any thread; atomic). */
void SetSpatialIndexDefault(bool on);

/**
 * A non-owning reference to a callable `bool(int obstacle)` (false: stop visiting), cheap to
 * pass by value. The callable must outlive the call it is passed to.
 */
class ObstacleVisitor {
 public:
  /** Refers to `f` (a lambda, a function object). */
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, ObstacleVisitor>>>
  ObstacleVisitor(F&& f)  // NOLINT(google-explicit-constructor): passed as a lambda
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
        call_([](void* object, int i) {
          return static_cast<bool>((*static_cast<std::remove_reference_t<F>*>(object))(i));
        }) {}
  /** Calls the callable on obstacle i; false asks the visiting query to stop. */
  bool operator()(int i) const { return call_(object_, i); }

 private:
  void* object_;
  bool (*call_)(void*, int);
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
 * Spatial index (DESIGN §15): two static bounding-volume hierarchies (AabbTree) per Scenario,
 * shared like the FCL shapes: one over the static obstacles' world-frame boxes, one over the
 * dynamic pool, each moving obstacle by the box of its sweep sphere grown by its bounding
 * radius (every place its shape can be, at any time and phase), so that nothing is rebuilt per
 * SetTime and a query's cost follows the obstacles near it, not their number. NearestK and
 * MinClearance(At) then visit tree nodes and obstacles smallest bound first (a node's bound:
 * the signed distance to its box less the UAV radius and 2 µm) with the same staged bounds and
 * tie rule as above; ForEachWithin, the static-obstacle queries and RayScene visit only what a
 * box test cannot rule out. The answers are bit-identical with the index off (set_indexed).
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
   * With fewer active obstacles than this (static ones for the static-obstacle queries), the
   * queries walk them all even when indexed(): faster there (bench/index_bench.cpp,
   * BM_WorldNearestK: the crossover lies between 32 and 64 obstacles). The answers are the same.
   */
  static constexpr int kIndexMinObstacles = 48;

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
   * Visits, in active() order, every active obstacle i with SweepLowerBound(i, p,
   * extrapolation_s) < range_m: every other active obstacle keeps clearance ≥ range_m from a
   * UAV at p wherever its trajectory puts it (with extrapolation_s > 0: also when its centre is
   * moved on at its velocity for up to extrapolation_s seconds, as SweepLowerBound). What a
   * caller walking active() and skipping by SweepLowerBound would visit, in the same order,
   * without walking every obstacle (with the index). For an obstacle that does not move,
   * SweepLowerBound is ClearanceLowerBound at its centre. Stops when `visit` returns false.
   * @param range_m metres (any value; +inf visits every active obstacle).
   * @param extrapolation_s seconds, ≥ 0 (a negative value is taken as 0 for the index's reach).
   * @param static_only visit only the static obstacles (not Obstacle::dynamic): the map's part
   *   of what a UAV knows, its moving obstacles coming from tracks instead.
   */
  void ForEachWithin(const Eigen::Vector3d& p, double range_m, double extrapolation_s,
                     ObstacleVisitor visit, bool static_only = false) const;
  /** ForEachWithin's obstacles into *out (cleared first; its storage is reused), active() order. */
  void CandidatesNear(const Eigen::Vector3d& p, double range_m, double extrapolation_s,
                      std::vector<int>* out, bool static_only = false) const;

  /**
   * Visits, in active() order, every active obstacle (only the static ones with static_only)
   * that may meet the ray origin + t·direction at some t ∈ [0, max_range_m], wherever its
   * trajectory puts it; no other one can (with the index: its box is missed; without it every
   * one is visited). Stops when `visit` returns false. direction: any finite vector.
   */
  void ForEachOnRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                    double max_range_m, bool static_only, ObstacleVisitor visit) const;

  /**
   * Smallest clearance from the UAV sphere at p to the scenario's static obstacles (the first
   * Scenario::num_static() entries, always active), metres; +inf with none. Bit for bit the
   * minimum over them of ClearanceTo(i, p).distance_m.
   */
  double MinStaticClearance(const Eigen::Vector3d& p) const;
  /**
   * Visits every static obstacle that may have ClearanceTo(i, p).distance_m < range_m; every
   * static obstacle not visited has clearance > range_m at p. In no promised order (the index's;
   * ascending without it, when every static obstacle is visited). Stops when `visit` returns
   * false.
   */
  void ForEachStaticWithin(const Eigen::Vector3d& p, double range_m, ObstacleVisitor visit) const;
  /**
   * As ForEachStaticWithin for the segment a–b: every static obstacle not visited has clearance
   * > range_m at every point of the segment.
   */
  void ForEachStaticNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                double range_m, ObstacleVisitor visit) const;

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
  /**
   * For tests and benchmarks: with `on` (the default: SpatialIndexDefault()), the queries use
   * the spatial index; without it, they walk every active obstacle with the culling bounds, as
   * before the index existed. set_exhaustive(true) overrides both. The answers are the same
   * bit for bit either way. Copies keep the setting.
   */
  void set_indexed(bool on) { indexed_ = on; }
  /** Whether queries use the spatial index (set_indexed). */
  bool indexed() const { return indexed_; }
  /**
   * The static obstacles' bounding-volume hierarchy (ids: obstacle indices, boxes: world-frame
   * bounds), shared by every World on the scenario; null when !indexed().
   */
  std::shared_ptr<const AabbTree> static_index() const;

 private:
  struct Impl;
  // Whether a query over n obstacles goes through the index.
  bool UsesIndex(size_t n) const {
    return indexed_ && !exhaustive_ && n >= static_cast<size_t>(kIndexMinObstacles);
  }
  // One FCL query against obstacle i centred at `center` with that pose (fcl::Transform3d).
  ObstacleClearance Query(int i, const Eigen::Vector3d& p, const Eigen::Vector3d& center,
                          const Eigen::Isometry3d& pose) const;

  // Visits the active obstacles in ascending lower bound (a moving one's first from its sweep,
  // then from its centre at time_) and computes the exact clearance of those that can enter
  // `all` (or, with `moving`, the moving list); the lists as NearestK's.
  // Moving obstacles at time t.
  void CulledNearestK(const Eigen::Vector3d& p, double t, int k, ObstacleClearance* all,
                      int* num_all, ObstacleClearance* moving, int* num_moving) const;
  // The same answer from the spatial index: tree nodes and obstacles smallest bound first; with
  // static_only, over the static obstacles alone (`moving` must then be null).
  void IndexedNearestK(const Eigen::Vector3d& p, double t, int k, bool static_only,
                       ObstacleClearance* all, int* num_all, ObstacleClearance* moving,
                       int* num_moving) const;

  std::shared_ptr<const Scenario> scenario_;
  double uav_radius_ = 0.0;
  double time_ = 0.0;
  bool exhaustive_ = false;
  bool indexed_ = SpatialIndexDefault();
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

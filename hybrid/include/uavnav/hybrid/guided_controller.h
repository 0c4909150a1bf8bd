#pragma once
/**
 * @file
 * Route guidance (DESIGN §14): a coarse route on the static map, planned once per mission and
 * replanned when progress stalls, whose look-ahead point a controller (the navigator policy)
 * flies to as its goal — the planner and SAC as one hybrid.
 */

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/observation_builder.h"
#include "uavnav/planning/grid_route.h"
#include "uavnav/planning/path.h"
#include "uavnav/planning/planner_config.h"

namespace uavnav::hybrid {

/**
 * Settings of GuidedController. The defaults of the lattice routes and of how they are flown
 * were chosen on validation streams (seeds 500000 + i of maps_train, traffic_train,
 * missions_train, generated_train, paper_train: 200 episodes each; large_train: 50; the shipped
 * navigator's seed 1, with the supervisor; the rule fixed before any test episode: the highest
 * success on the worst stream, then the fewest safety violations) against the RRT* routes with
 * a fixed 8 m look-ahead, then the clearance filter's bound and rate the same way:
 * docs/layouts.md, "Route guidance", has the tables.
 */
struct GuidanceConfig {
  /** Distance along the route from the UAV's projection to the inner controller's goal, m (> 0). */
  double lookahead_m = 8.0;
  /**
   * Near the static obstacles the look-ahead shrinks to the UAV's clearance to them, down to
   * this, m (0: always lookahead_m), so that the line to the look-ahead point does not cut a
   * corner of the route.
   */
  double lookahead_min_m = 2.0;
  /**
   * Hand the inner controller the look-ahead direction at up to this distance (the route's
   * remaining length at most) rather than the look-ahead point itself, so that it does not read
   * a goal a few metres off, m (0: the look-ahead point).
   */
  double extend_goal_m = 30.0;
  /** The goal is extended only where the UAV's clearance to the static obstacles is at least this,
   * m. */
  double extend_clearance_m = 8.0;
  /** Replan from where the UAV is when its route progress grew less than stall_progress_m in this
   * long, s (> 0). */
  double stall_time_s = 15.0;
  /** Progress along the route that counts as moving on, metres (> 0). */
  double stall_progress_m = 2.0;
  /**
   * Grid routes: a stall marks a sphere of this radius about the look-ahead point the flight
   * could not reach, which the later routes of the flight keep clear of (the static map alone
   * would give the same route again), m (0: none).
   */
  double stall_avoid_radius_m = 4.0;
  /**
   * A clearance filter on the velocity the inner controller commands (a control barrier
   * function on the static clearance c, UAV sphere to surface): the rate at which c falls is
   * held to keep_rate_per_s · (c − keep_clearance_m), so the UAV slows its approach to a static
   * obstacle and stops it at keep_clearance_m (below it, moves away); the velocity changes only
   * along the clearance's gradient. Where the route passes nearer than that (a narrow gap) the
   * bound is the route's clearance at the UAV's projection on it, and near a goal closer than
   * that to an obstacle the goal's clearance plus half the UAV's distance to the goal, so the
   * route and the goal stay flyable. m (0: no filter). Moving obstacles are left to the inner controller and the
   * supervisor.
   */
  double keep_clearance_m = 3.0;
  /** The filter's rate, 1/s (> 0): how fast the clearance may fall per metre above the bound. */
  double keep_rate_per_s = 0.5;
  /**
   * Grid routes: when none keeps grid.safety_distance_m (a start enclosed by walls closer than
   * that), one that keeps this, m (0 or ≥ grid.safety_distance_m: none; the flight is then
   * unguided).
   */
  double grid_fallback_clearance_m = 2.0;
  /** Plan routes with `grid` (A* on a lattice) rather than `planner` (OMPL RRT*). */
  bool grid_route = true;
  /** The lattice route planner (deterministic; a preferred clearance in one search). */
  planning::GridRouteConfig grid;
  /**
   * On maps wider than coarse_above_m (x or y) the lattice is coarse_resolution_m apart instead
   * of grid.resolution_m: on kilometre maps a 1 m lattice costs seconds a route (the search
   * floods the space behind long walls), a 2 m one milliseconds.
   */
  double coarse_above_m = 250.0;
  /** The lattice spacing on maps wider than coarse_above_m, m (> 0). */
  double coarse_resolution_m = 2.0;
  /** The RRT* route planner (on the static map; iteration budgets keep it repeatable). */
  planning::PlannerConfig planner;
  /** RRT*'s safety distance for a second try when the first finds no path, m (0: none). */
  double fallback_clearance_m = 0.0;

  /**
   * The deployed guidance for an env (chosen on validation streams; the definition says how):
   * routes at the env's UAV radius, climbing only where the env cannot descend.
   */
  static GuidanceConfig For(const EnvConfig& env);
  /** @throws geometry::ConfigError "<source>: <field>: ..." for the first bad field. */
  void Validate(const std::string& source = "GuidanceConfig") const;
};

/**
 * Wraps a controller that flies to a goal (the navigator's `egocentric` policy reads the goal
 * as a direction and a squashed distance) and hands it, instead of the mission's goal, a point
 * ahead along a route around the static obstacles. The route is planned at Reset from the
 * perceived start to the goal on the map — by default A* on a lattice (planning::GridRoutePlanner:
 * deterministic, 2.5 m from the static obstacles and 4.5 m where there is room), else the
 * tracker's RRT* — and replanned from the UAV's position when its progress along the route
 * stalls (a pocket the route did not foresee, a detour around traffic); a grid replan keeps
 * clear of the points earlier routes could not be flown to. Moving obstacles are left to the
 * inner controller. Without a route (no plan found) the inner controller flies to the goal.
 *
 * The point handed on: lookahead_m along the route from the UAV's projection on it, nearer
 * (down to lookahead_min_m) where the UAV is nearer than that to a static obstacle, so that the
 * line to it does not cut the route's corners; in the open (clearance ≥ extend_clearance_m)
 * pushed out along the same direction to extend_goal_m (at most what is left of the route), so
 * that the policy does not read a goal a few metres off (it rushes at near goals: safety
 * violations in traffic fell from 52 % to 16 % of the episodes on traffic_train's validation
 * stream). Near the end it is the goal itself.
 *
 * The inner controller sees a copy of the perceived state with that point as its goal, and an
 * observation written for it (its own ObservationBuilder, frame and all); its action is turned
 * into the world velocity it flies, passed through the clearance filter (keep_clearance_m: the
 * approach to a static obstacle slowed and stopped 3 m off) and handed on in the caller's frame.
 */
class GuidedController : public Controller {
 public:
  /** @throws geometry::ConfigError for a bad config or a null inner controller. */
  GuidedController(std::unique_ptr<Controller> inner, GuidanceConfig config);
  GuidedController(const GuidedController& other);

  /** The inner controller's name (the method name says "guided"). */
  std::string name() const override { return inner_->name(); }
  void Reset(const PerceivedState& state, const FlightContext& context, uint64_t seed) override;
  policy::Action Act(const ControlInput& input) override;
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<GuidedController>(*this);
  }
  /** The route reads the static map only: the inner controller's range. */
  double track_range_m() const override { return inner_->track_range_m(); }

  /**
   * Act's route step without the inner controller: advances the progress along the route from
   * `state` (replanning when it stalls) and writes what the inner controller sees — the state
   * with the look-ahead goal (guided_state()), its frame (frame()) and its observation
   * (observation()). Act calls it once a decision; a learner that acts in the inner
   * controller's place (GuidedEnv, training) calls it instead, so both see the same.
   */
  void Guide(const PerceivedState& state);
  /** The perceived state with the look-ahead point as the goal (after Reset or Guide). */
  const PerceivedState& guided_state() const { return guided_; }
  /** The inner controller's observation frame: its actions are read in it. */
  const ActionFrame& frame() const { return builder_.frame(); }
  /** The inner controller's observation of guided_state() (after Guide). */
  const policy::Observation& observation() const { return observation_; }

  /**
   * A velocity of the inner controller through the clearance filter (keep_clearance_m) at the
   * state last given to Guide: what Act flies; GuidedEnv flies a learner's actions through it
   * too.
   */
  Eigen::Vector3d KeepClear(Eigen::Vector3d v) const;
  /** The route being followed (empty without a plan). */
  const planning::Path& route() const { return route_; }
  /** Route plans made since Reset (1 after a successful Reset, more after stalls). */
  int plans() const { return plans_; }
  /** The inner controller. */
  const Controller& inner() const { return *inner_; }

 private:
  // Plans route_ from p to goal_ on the map (RRT*: seed offset plans_).
  void Plan(const geometry::World& map, const Eigen::Vector3d& p);
  // The route from p to goal_ (empty: none), by the configured planner.
  planning::Path PlanRoute(const geometry::World& map, const Eigen::Vector3d& p);

  std::unique_ptr<Controller> inner_;
  GuidanceConfig config_;
  FlightContext context_;
  ObservationBuilder builder_;
  policy::Observation observation_;
  PerceivedState guided_;  // scratch: the state with the look-ahead goal
  planning::Path route_;
  double route_length_m_ = 0.0;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  double goal_clearance_m_ = std::numeric_limits<double>::infinity();  // the goal's, static
  // The UAV's static clearance at guided_.position (Guide; +inf when nothing reads it).
  double static_clearance_m_ = std::numeric_limits<double>::infinity();
  double progress_m_ = 0.0;
  double best_progress_m_ = 0.0;  // largest progress since the last mark
  double mark_progress_m_ = 0.0;  // progress at the last stall check
  double mark_time_s_ = 0.0;      // time of the last stall check
  int plans_ = 0;
  // The last flight's first route and what it was planned for (Reset reuses it).
  std::shared_ptr<const geometry::Scenario> first_route_map_;
  Eigen::Vector3d first_route_start_ = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Vector3d first_route_goal_ = Eigen::Vector3d::Constant(std::nan(""));
  planning::Path first_route_;
  std::vector<planning::SphereObstacle> avoid_;  // where the flight stalled (grid routes)
  // The lattice planner of the last map (its clearance index), built on first use; not copied.
  std::unique_ptr<planning::GridRoutePlanner> grid_;
  std::unique_ptr<planning::GridRoutePlanner> grid_fallback_;  // at grid_fallback_clearance_m
};

}  // namespace uavnav::hybrid

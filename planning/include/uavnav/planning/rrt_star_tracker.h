#pragma once
/**
 * @file
 * The RRT*-tracking baseline controller: plan, follow, replan (DESIGN §5).
 */

#include <Eigen/Core>
#include <memory>

#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/tracked_obstacle.h"
#include "uavnav/geometry/world.h"
#include "uavnav/planning/path.h"
#include "uavnav/planning/planner_config.h"
#include "uavnav/planning/reference_planner.h"
#include "uavnav/planning/velocity_limits.h"

namespace uavnav::planning {

/**
 * The tracker's default plan around the static obstacles (once per start/goal pair): RRT*,
 * stopped 2000 iterations after the first solution (0.1-0.4 s; iteration counts, so every run
 * and thread flies the same path; at most 100 000 iterations, a 5 s clock as a guard), climbing
 * only, 2.5 m planned clearance (0.5 m above the 2 m safety distance, so that pure pursuit's
 * corner cutting and the acceleration lag stay outside the safety distance).
 */
PlannerConfig DefaultTrackerInitialPlanner();

/**
 * The tracker's default replanning: RRT*, stop 150 iterations after the first solution or after
 * 60 000 iterations without one (counts, not the clock, so that a loaded machine flies the same
 * episodes; a 30 s clock only guards against a pathological scene), climbing only, 2.5 m planned
 * clearance.
 */
PlannerConfig DefaultTrackerReplanner();

/** Settings of RrtStarTracker. */
struct RrtStarTrackerConfig {
  /** The plan around the static obstacles made by Reset (cached per start/goal pair). */
  PlannerConfig initial_planner = DefaultTrackerInitialPlanner();
  /** The replans around static obstacles plus frozen moving ones. */
  PlannerConfig replan_planner = DefaultTrackerReplanner();
  /** Command limits (default: the policy's, no descent). */
  VelocityLimits limits;
  /** Pure-pursuit lookahead along the path, metres (> 0). */
  double lookahead_m = 2.0;
  /**
   * Reuse what the last plan knows (issue 23): keep following the path while the blocking check
   * (every Command) finds the next blocked_horizon_m clear, so no periodic planner runs; every
   * replan_period_s try a shortcut instead (a straight connection onto a later point of the
   * current or the static path, when clear and shorter); a blocked path is replaced by the
   * straight line to the goal when that is clear, else by a new plan. false: replan with the
   * planner every replan_period_s and when blocked (the tracker before issue 23).
   */
  bool reuse_path = true;
  /** Periodic replanning interval (with reuse_path: of the shortcut tries), seconds (> 0). */
  double replan_period_s = 1.0;
  /** Shortest interval between two replans triggered by a blocked path, seconds (>= 0). */
  double min_replan_interval_s = 0.3;
  /**
   * With reuse_path, shortest interval between a replan that found nothing and the next one,
   * seconds (>= 0): a blocked path is otherwise retried at every Command.
   */
  double failed_replan_interval_s = 1.0;

  /** Inflation of a moving obstacle's bounding radius when frozen for planning, metres. */
  double dynamic_margin_m = 1.0;
  /** How far ahead along the path the blocking check looks, metres (> 0). */
  double blocked_horizon_m = 8.0;
  /** Spacing of the blocking check's samples, metres (> 0). */
  double blocked_check_step_m = 0.25;
  /** Near the goal the speed is at most gain × distance, 1/s (> 0). */
  double arrival_gain_per_s = 1.5;

  /** @throws geometry::ConfigError("RrtStarTrackerConfig", field, ...) for a bad field. */
  void Validate() const;
};

/** Counters of the current episode (since Reset). */
struct RrtStarTrackerStats {
  /** Command() calls. */
  int steps = 0;
  /** Replans run (periodic and blocked), successful or not. */
  int replans = 0;
  /** Replans run because a moving obstacle blocked the path ahead. */
  int blocked_replans = 0;
  /** Replans that found no path (the previous path was kept). */
  int failed_replans = 0;
  /** Replans answered by the straight line to the goal (reuse_path), no planner run. */
  int direct_replans = 0;
  /** Paths shortened by a shortcut onto the current or the static path (reuse_path). */
  int shortcuts = 0;
  /** Steps on which the path ahead was blocked. */
  int blocked_steps = 0;
  /** Planner iterations of the replans (all their planner runs). */
  int64_t replan_iterations = 0;
  /** Wall time of the replans, seconds. */
  double replan_time_s = 0.0;
  /** Longest single replan, seconds. */
  double max_replan_time_s = 0.0;
  /** Wall time inside Command() including replans, seconds (ms per step = 1000 × this / steps). */
  double command_time_s = 0.0;
  /** Whether Reset's static plan was solved (else the tracker follows the straight line). */
  bool initial_plan_solved = false;
};

/**
 * A classic-planner baseline controller. Reset() plans once around the static obstacles
 * (cached across episodes with the same scenario, start and goal; a new layout is planned
 * anew). Command() follows the current path by pure pursuit at the speed limits. At every
 * Command it checks the next blocked_horizon_m of path against the moving obstacles, frozen at
 * their current positions and inflated by dynamic_margin_m (the tracker's prediction): the path
 * is blocked when one comes within the planner's safety distance of it. A blocked path is
 * replanned (at most every min_replan_interval_s) around the static obstacles and the frozen
 * ones: with reuse_path (the default) by the straight line to the goal when that is clear, else
 * by a new path to the goal, and every replan_period_s a shortcut may shorten the path (a detour
 * around an obstacle that has moved on returns to the static plan) without running the planner;
 * without reuse_path the planner also runs every replan_period_s. A failed replan keeps the last
 * good path.
 *
 * Plans are climbing-only (PlannerConfig::monotone_altitude) by default, as the paper's UAV
 * cannot descend; hybrid's factory turns that off for an env whose envelope can descend.
 * A moving obstacle whose inflated sphere already covers the UAV or the goal is shrunk for that
 * replan so that the query stays valid; when the UAV is inside a static obstacle's planned
 * clearance (after cutting a corner), the replan starts from the path's lookahead point instead.
 *
 * Stateful (one instance, or copy, per concurrently flown episode); not thread-safe.
 */
class RrtStarTracker {
 public:
  /**
   * @param scenario the scene whose static obstacles are planned around; the World passed to
   * Command() must be built on the same scenario.
   * @param config validated here.
   * @throws geometry::ConfigError for a bad config or a null scenario.
   */
  RrtStarTracker(std::shared_ptr<const geometry::Scenario> scenario,
                 RrtStarTrackerConfig config = {});
  ~RrtStarTracker();
  /**
   * A copy continues from the same state (path, timers, counters, cached static plan), e.g. to
   * clone a controller per evaluation thread.
   */
  RrtStarTracker(const RrtStarTracker& other);
  /** Copy assignment, as the copy constructor. */
  RrtStarTracker& operator=(const RrtStarTracker& other);
  /** Moves the state; the moved-from tracker may only be assigned or destroyed. */
  RrtStarTracker(RrtStarTracker&&) noexcept;
  /** Move assignment, as the move constructor. */
  RrtStarTracker& operator=(RrtStarTracker&&) noexcept;

  /** Starts an episode: plans (or reuses) the static path and clears timers and counters. */
  void Reset(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

  /**
   * Starts an episode on `scenario` (e.g. the env's current layout, UavNavEnv::scenario_ptr()):
   * when it is not the scenario planned for so far, the planners are rebuilt on its static
   * obstacles and the cached static plan is dropped; then as Reset(start, goal). The World
   * passed to Command() must then be built on `scenario`.
   * @throws geometry::ConfigError for a null scenario.
   */
  void Reset(std::shared_ptr<const geometry::Scenario> scenario, const Eigen::Vector3d& start,
             const Eigen::Vector3d& goal);

  /**
   * Velocity command (m/s, within config().limits) for a UAV at position p with velocity v at
   * time t (seconds since the episode start, non-decreasing), with the moving obstacles as
   * tracked at time t (`tracks`: shapes from `map`'s scenario, the one planned on). Only the
   * tracks are seen of the moving obstacles; `map` gives the UAV radius and the shapes.
   * Precondition: Reset() was called.
   */
  Eigen::Vector3d Command(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                          const geometry::World& map,
                          const std::vector<geometry::TrackedObstacle>& tracks);
  /**
   * The same with every active moving obstacle of `world` (at time t) tracked exactly: the
   * truth, for tests and tools that hold a World.
   */
  Eigen::Vector3d Command(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                          const geometry::World& world);

  /** The path being followed. */
  const Path& path() const;
  /**
   * Arc length along path() of the UAV's projection at the last Command, metres: the blocking
   * check looks at [progress_m(), progress_m() + blocked_horizon_m].
   */
  double progress_m() const;
  /** The static plan made (or reused) by the last Reset. */
  const Path& static_path() const;
  /** This episode's counters. */
  const RrtStarTrackerStats& stats() const;
  /** The validated configuration. */
  const RrtStarTrackerConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavnav::planning

#pragma once
/**
 * @file
 * A coarse route on the static map by A* over a lattice: deterministic (no random draws, no
 * clock), cheap on kilometre maps, and clear of the obstacles by a preferred distance where the
 * map leaves room — what route guidance (hybrid/guided_controller.h) flies its look-ahead point
 * along.
 */

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "uavnav/geometry/scenario.h"
#include "uavnav/planning/path.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::geometry {
class World;
}

namespace uavnav::planning {

/** Settings of GridRoutePlanner. */
struct GridRouteConfig {
  /** Lattice spacing, metres (> 0): cells are start + resolution · (i, j, k). */
  double resolution_m = 1.0;
  /**
   * Least clearance of the route (UAV sphere to the static obstacles, surface to surface),
   * metres (≥ 0): at every cell, and along every move by the clearance's 1-Lipschitz bound from
   * its ends and its midpoint. From a start nearer than this the route leaves by cells of
   * growing clearance, never below the start's; a goal nearer than this is reached by a last
   * move at the goal's own clearance.
   */
  double safety_distance_m = 2.5;
  /** Clearance below which a move costs more, metres (≥ safety_distance_m). */
  double preferred_clearance_m = 4.5;
  /**
   * A move's cost is its length × (1 + clearance_weight · x²), x = the shortfall of its ends'
   * clearance below preferred_clearance_m over (preferred − safety) (≥ 0; 0: shortest route).
   */
  double clearance_weight = 4.0;
  /**
   * A* heuristic: this × the lattice distance to the goal (the least length of 26-connected
   * moves; ≥ 1; > 1 trades length for speed).
   */
  double heuristic_weight = 1.0;
  /**
   * The straight distance as the heuristic instead of the lattice distance: weaker, the search
   * floods (up to the budget on kilometre maps); for comparisons (bench/planning_bench.cpp).
   */
  bool straight_heuristic = false;
  /** Radius of the UAV sphere in the clearance, metres (≥ 0). */
  double uav_radius_m = 0.3;
  /** Climbing only: no move descends, cells between the start's and the goal's altitude. */
  bool monotone_altitude = false;
  /** A search gives up after this many cell expansions (> 0): the deterministic budget. */
  int64_t max_expansions = 300000;
  /**
   * When a search spends its budget, it is run again this many times (≥ 0), each with the
   * heuristic weight doubled: greedier, cheaper, longer routes rather than none.
   */
  int greedier_retries = 2;

  /** @throws geometry::ConfigError "<source>: <field>: ..." for the first bad field. */
  void Validate(const std::string& source = "GridRouteConfig") const;
};

/** What GridRoutePlanner::Plan found. */
struct GridRoute {
  /** Start, the lattice cells where the route turns, goal; empty when none was found. */
  Path waypoints;
  /** Cells expanded by the searches (every retry's). */
  int64_t expansions = 0;
  /** Clearance queries made (the searches' cost). */
  int64_t clearance_queries = 0;

  bool found() const { return !waypoints.empty(); }
};

/**
 * A* from a start to a goal over the 26-connected lattice aligned with the start, inside the
 * scenario's bounds and above its minimum altitude, on its static obstacles only.
 *
 * A cell's clearance is queried lazily (World::MinStaticClearance), and only where it matters: a
 * neighbour of a cell whose clearance c is known lies at least c − d from every obstacle (the
 * clearance is 1-Lipschitz), and when that bound already reaches preferred_clearance_m the
 * neighbour is valid and costs its length without a query — in open space the search walks
 * on bounds. The heuristic is the lattice distance (the least length of 26-connected moves);
 * costs equal to the micrometre tie, and ties break towards the smaller cost-so-far plus
 * straight distance to the goal (the order the straight-distance heuristic would give), then
 * the larger cost-so-far. In open space every lattice path of the box between start and goal
 * costs the same, and the search opens much of that box (the budget bounds it).
 * The route is the cells' path with straight runs merged. Thread-compatible: Plan is const.
 */
class GridRoutePlanner {
 public:
  /** @throws geometry::ConfigError for a bad config or a null scenario. */
  GridRoutePlanner(std::shared_ptr<const geometry::Scenario> scenario, GridRouteConfig config);
  ~GridRoutePlanner();
  GridRoutePlanner(const GridRoutePlanner&);
  GridRoutePlanner(GridRoutePlanner&&) noexcept;
  GridRoutePlanner& operator=(GridRoutePlanner&&) noexcept;

  /**
   * The route from start to goal (found() false: none within the budget, or none exists),
   * keeping its clearance to `avoid` too (spheres counted as obstacles: e.g. where a flight
   * stalled).
   */
  GridRoute Plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                 const std::vector<SphereObstacle>& avoid = {}) const;

  /**
   * A planner of the same scenario with another config (e.g. another safety distance), sharing
   * this one's World (its shapes and index) when the UAV radius is the same.
   * @throws geometry::ConfigError for a bad config.
   */
  GridRoutePlanner WithConfig(GridRouteConfig config) const;

  const GridRouteConfig& config() const { return config_; }
  const std::shared_ptr<const geometry::Scenario>& scenario() const { return scenario_; }

 private:
  std::shared_ptr<const geometry::Scenario> scenario_;
  GridRouteConfig config_;
  std::shared_ptr<const geometry::World> world_;  // the static obstacles' clearance (immutable)
};

}  // namespace uavnav::planning

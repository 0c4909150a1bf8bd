#pragma once
/**
 * @file
 * OMPL reference paths in R³ around the static obstacles (DESIGN §5).
 */

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/tracked_obstacle.h"
#include "uavnav/geometry/world.h"
#include "uavnav/planning/path.h"
#include "uavnav/planning/planner_config.h"

namespace uavnav::planning {

/** A sphere obstacle in the world frame: e.g. a moving obstacle frozen and inflated. */
struct SphereObstacle {
  /** Centre, world frame, metres. */
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /** Radius, metres (>= 0). */
  double radius_m = 0.0;
};

/**
 * The active dynamic obstacles of `world` at its current time as spheres: centre = the
 * obstacle's position, radius = its shape's bounding radius + margin_m.
 */
std::vector<SphereObstacle> DynamicObstaclesAsSpheres(const geometry::World& world,
                                                      double margin_m);

/**
 * Tracked moving obstacles as spheres, in the order given: centre = the track's centre, radius =
 * the bounding radius of its shape in `scenario` + margin_m.
 */
std::vector<SphereObstacle> TracksAsSpheres(const geometry::Scenario& scenario,
                                            const std::vector<geometry::TrackedObstacle>& tracks,
                                            double margin_m);

/** How a planning query ended (an expected outcome, not an error: STYLE tier 2). */
enum class PlanStatus {
  kSolved,        ///< "solved": an exact path from start to goal
  kApproximate,   ///< "approximate": OMPL's best path towards the goal; it does not reach it
  kNoPath,        ///< "no_path": nothing found within the limits
  kInvalidStart,  ///< "invalid_start": the start is out of bounds or too close to an obstacle
  kInvalidGoal,   ///< "invalid_goal": the goal is out of bounds or too close to an obstacle
};

/** The status names of outputs: "solved", "approximate", "no_path", "invalid_start", "invalid_goal". */
const core::EnumNames<PlanStatus>& PlanStatusNames();

/** "solved", "approximate", "no_path", "invalid_start", "invalid_goal". */
std::string ToString(PlanStatus status);

/** What a planning query returns. */
struct PlanResult {
  /** How the query ended. */
  PlanStatus status = PlanStatus::kNoPath;
  /** The planner that answered it. */
  PlannerType planner = PlannerType::kRrtStar;
  /**
   * The path, start first. For kSolved it starts exactly at the start and ends exactly at the
   * goal; for kApproximate it ends where OMPL got closest; empty otherwise.
   */
  Path waypoints;
  /** Length of waypoints, metres (0 when empty). */
  double length_m = 0.0;
  /** Wall time of the whole query (setup, solve, simplification), seconds. */
  double planning_time_s = 0.0;
  /**
   * Wall time until the planner reported its first exact solution, seconds; NaN when unknown
   * (PRM* reports no intermediate solutions) or when there was none.
   */
  double first_solution_time_s = 0.0;
  /** Planner iterations (termination-condition evaluations). */
  int64_t iterations = 0;
  /**
   * Smallest clearance of the UAV sphere along waypoints (sampled every 0.05 m) to the
   * obstacles this query avoided (static obstacles plus extra spheres), metres; +inf when
   * there are none, NaN when waypoints is empty.
   */
  double min_clearance_m = 0.0;

  /** True for kSolved. */
  bool solved() const { return status == PlanStatus::kSolved; }
};

/** One planning query: end points and extra obstacles for this query only. */
struct PlanQuery {
  /** Start position, metres. */
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  /** Goal position, metres. */
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  /** Spheres avoided in this query in addition to the static obstacles. */
  std::vector<SphereObstacle> extra_obstacles;
  /** Added to PlannerConfig::seed for this query (e.g. a replan counter). */
  uint32_t seed_offset = 0;
};

/**
 * Plans collision-free reference paths with OMPL in R³: x, y within the scenario bounds, z
 * between max(bounds min z, min_altitude) and the bounds' max z. A state is valid when the
 * UAV sphere (PlannerConfig::uav_radius_m) keeps at least safety_distance_m of surface-to-surface
 * clearance to every static obstacle (exact World/FCL queries), plus any extra spheres; motions
 * are checked every validity_resolution_m. The validity checker reports that real clearance via
 * OMPL's clearance(). The found path is shortened with PathSimplifier.
 *
 * Internally a state must clear the safety distance by 2 mm more than asked: between two checks
 * 0.1 m apart the clearance can dip by about h²/(8·(r + d)) ≈ 0.5 mm, so a returned path keeps
 * the full safety distance at every point, not only at the checked ones.
 *
 * Plan() is const and thread-safe: each call builds its own OMPL objects. OMPL's log level is set
 * to warnings once, process-wide, by the first constructor (the tracker replans thousands of
 * times; OMPL's info lines would flood stderr).
 */
class ReferencePlanner {
 public:
  /**
   * @param scenario the obstacles and bounds; shared, never modified.
   * @param config validated here.
   * @throws geometry::ConfigError for a bad config.
   */
  ReferencePlanner(std::shared_ptr<const geometry::Scenario> scenario, PlannerConfig config);
  ~ReferencePlanner();
  /** Copies share the scenario and copy the config and geometry. */
  ReferencePlanner(const ReferencePlanner& other);
  /** Copy assignment, as the copy constructor. */
  ReferencePlanner& operator=(const ReferencePlanner& other);
  /** Moves the planner; the moved-from one may only be assigned or destroyed. */
  ReferencePlanner(ReferencePlanner&&) noexcept;
  /** Move assignment, as the move constructor. */
  ReferencePlanner& operator=(ReferencePlanner&&) noexcept;

  /** From the scenario's start to its goal (with its dynamic obstacles if the config says so). */
  PlanResult Plan() const;
  /** One query; the config's frozen dynamic obstacles (if any) are added to its extra ones. */
  PlanResult Plan(const PlanQuery& query) const;

  /**
   * Clearance of the UAV sphere at p to the static obstacles, the config's frozen dynamic
   * obstacles and `extra`, metres (+inf when there is nothing).
   */
  double Clearance(const Eigen::Vector3d& p, const std::vector<SphereObstacle>& extra = {}) const;
  /** True when p is within the planning bounds and Clearance(p, extra) >= safety distance. */
  bool IsValid(const Eigen::Vector3d& p, const std::vector<SphereObstacle>& extra = {}) const;
  /**
   * True when the polyline is one a Plan() of this planner could return: every waypoint within
   * the planning bounds, the first one valid, and every segment passing the planner's motion
   * check (its states every validity_resolution_m keep the safety distance plus the internal
   * 2 mm margin to the static obstacles, the config's frozen ones and `extra`; no descending
   * segment when monotone_altitude). False for an empty path. Cheap for segments far from every
   * obstacle (bounding spheres first), e.g. to check whether a path is still clear.
   */
  bool PathValid(const Path& path, const std::vector<SphereObstacle>& extra = {}) const;
  /**
   * Smallest Clearance along the polyline, sampled every step_m (every waypoint included);
   * +inf with no obstacles, NaN for an empty path.
   */
  double PathClearance(const Path& path, const std::vector<SphereObstacle>& extra = {},
                       double step_m = 0.05) const;

  /** The validated configuration. */
  const PlannerConfig& config() const;
  /** The scenario it plans in. */
  const geometry::Scenario& scenario() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/**
 * Sets OMPL's process-global seed (ompl::RNG::setSeed), which seeds the generators this
 * library cannot reach (InformedRRT*'s ellipsoid sampler, BIT*). It only takes effect before
 * OMPL creates its first generator in the process (OMPL logs an error otherwise), so call it
 * first thing, e.g. at the start of the `plan` command. seed 0 is ignored by OMPL.
 */
void SeedOmplGlobalRng(uint32_t seed);

}  // namespace uavnav::planning

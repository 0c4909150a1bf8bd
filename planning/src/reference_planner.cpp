#include "uavnav/planning/reference_planner.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <utility>

#include "ompl_problem.h"
#include "planning_internal.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using internal::OmplSeed;
using internal::ToVector;

namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void QuietOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// ReferencePlanner

struct ReferencePlanner::Impl {
  std::shared_ptr<const geometry::Scenario> scenario;
  PlannerConfig config;
  geometry::World world;  // static obstacles (queried by index < num_static)
  std::vector<SphereObstacle> frozen_dynamic;
  Eigen::Vector3d low, high;  // planning bounds

  Impl(std::shared_ptr<const geometry::Scenario> s, PlannerConfig c)
      : scenario(std::move(s)), config(std::move(c)), world(scenario, config.uav_radius_m) {
    low = scenario->bounds_min();
    high = scenario->bounds_max();
    low.z() = std::max(low.z(), scenario->min_altitude());
    if (config.include_dynamic_obstacles) {
      geometry::World moving(scenario, config.uav_radius_m);
      moving.SetTime(config.dynamic_time_s);
      frozen_dynamic = DynamicObstaclesAsSpheres(moving, config.dynamic_margin_m);
    }
  }

  bool InBounds(const Eigen::Vector3d& p) const {
    return (p.array() >= low.array()).all() && (p.array() <= high.array()).all();
  }
};

ReferencePlanner::ReferencePlanner(std::shared_ptr<const geometry::Scenario> scenario,
                                   PlannerConfig config) {
  if (!scenario) throw geometry::ConfigError("ReferencePlanner", "scenario", "must not be null");
  config.Validate();
  QuietOmplOnce();
  impl_ = std::make_unique<Impl>(std::move(scenario), std::move(config));
}

ReferencePlanner::~ReferencePlanner() = default;
ReferencePlanner::ReferencePlanner(const ReferencePlanner& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
ReferencePlanner& ReferencePlanner::operator=(const ReferencePlanner& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
ReferencePlanner::ReferencePlanner(ReferencePlanner&&) noexcept = default;
ReferencePlanner& ReferencePlanner::operator=(ReferencePlanner&&) noexcept = default;

const PlannerConfig& ReferencePlanner::config() const { return impl_->config; }
const geometry::Scenario& ReferencePlanner::scenario() const { return *impl_->scenario; }

double ReferencePlanner::Clearance(const Eigen::Vector3d& p,
                                   const std::vector<SphereObstacle>& extra) const {
  return ClearanceField(&impl_->world, impl_->config.uav_radius_m, &impl_->frozen_dynamic, &extra)
      .Clearance(p);
}

bool ReferencePlanner::IsValid(const Eigen::Vector3d& p,
                               const std::vector<SphereObstacle>& extra) const {
  return impl_->InBounds(p) && Clearance(p, extra) >= impl_->config.safety_distance_m;
}

bool ReferencePlanner::PathValid(const Path& path, const std::vector<SphereObstacle>& extra) const {
  if (path.empty()) return false;
  const PlannerConfig& config = impl_->config;
  const ClearanceField field(&impl_->world, config.uav_radius_m, &impl_->frozen_dynamic, &extra);
  const double required = config.safety_distance_m + kValidityMarginM;
  for (const Eigen::Vector3d& p : path) {
    if (!p.allFinite() || !impl_->InBounds(p)) return false;
  }
  if (!field.ClearanceAtLeast(path.front(), required)) return false;
  std::vector<int> near, active;
  std::vector<ClearanceField::Reach> reaches;
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d& a = path[i - 1];
    const Eigen::Vector3d& b = path[i];
    if (config.monotone_altitude && b.z() < a.z() - 1e-9) return false;
    // The states OMPL's discrete motion check would ask about, each only about the obstacles
    // that can reach it.
    field.NearSegment(a, b, required, &near);
    if (near.empty()) continue;
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / config.validity_resolution_m)));
    field.StateReaches(a, b, required, n, near, &reaches);
    const int failed = field.FirstFailingState(n, required, reaches, &active, [&](int j) {
      return j == n ? b : Eigen::Vector3d(a + (static_cast<double>(j) / n) * (b - a));
    });
    if (failed != 0) return false;
  }
  return true;
}

double ReferencePlanner::PathClearance(const Path& path, const std::vector<SphereObstacle>& extra,
                                       double step_m) const {
  if (path.empty()) return std::numeric_limits<double>::quiet_NaN();
  const ClearanceField field(&impl_->world, impl_->config.uav_radius_m, &impl_->frozen_dynamic,
                             &extra, /*index_spheres=*/true);
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : SamplePath(path, step_m))
    best = std::min(best, field.Clearance(p));
  return best;
}

PlanResult ReferencePlanner::Plan() const {
  PlanQuery query;
  query.start = impl_->scenario->start();
  query.goal = impl_->scenario->goal();
  return Plan(query);
}

PlanResult ReferencePlanner::Plan(const PlanQuery& query) const {
  const Clock::time_point t0 = Clock::now();
  const PlannerConfig& config = impl_->config;
  PlanResult result;
  result.planner = config.planner;
  result.first_solution_time_s = std::numeric_limits<double>::quiet_NaN();
  result.min_clearance_m = std::numeric_limits<double>::quiet_NaN();

  const ClearanceField field(&impl_->world, config.uav_radius_m, &impl_->frozen_dynamic,
                             &query.extra_obstacles, /*index_spheres=*/true);
  // 2 mm above the safety distance: the clearance between checks 0.1 m apart dips < 1 mm.
  const double required = config.safety_distance_m + kValidityMarginM;

  Eigen::Vector3d low = impl_->low;
  Eigen::Vector3d high = impl_->high;
  if (config.monotone_altitude) {
    // A climbing-only path stays between the start's and the goal's altitude.
    low.z() = std::max(low.z(), query.start.z());
    high.z() = std::min(high.z(), std::max(query.start.z(), query.goal.z()));
    high.z() = std::max(high.z(), low.z());  // a flat slab when start and goal are level
  }
  auto inside = [&](const Eigen::Vector3d& p) {
    return p.allFinite() && (p.array() >= low.array()).all() && (p.array() <= high.array()).all();
  };
  auto finish = [&](PlanStatus status) {
    result.status = status;
    result.planning_time_s = SecondsSince(t0);
    return result;
  };
  if (!inside(query.start) || field.Clearance(query.start) < required) {
    return finish(PlanStatus::kInvalidStart);
  }
  if (!inside(query.goal) || field.Clearance(query.goal) < required ||
      (config.monotone_altitude && query.goal.z() < query.start.z() - 1e-9)) {
    return finish(PlanStatus::kInvalidGoal);
  }

  const uint32_t seed = config.seed + query.seed_offset;
  const internal::OmplProblem problem =
      internal::MakeOmplProblem(config, low, high, &field, required, query.start, query.goal, seed);
  const ob::ProblemDefinitionPtr& pdef = problem.pdef;

  // RRT* and BIT* report each improved solution; the first one gives the first-solution time.
  std::atomic<bool> have_solution{false};
  std::atomic<double> first_solution_s{std::numeric_limits<double>::quiet_NaN()};
  pdef->setIntermediateSolutionCallback(
      [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
        if (!have_solution.exchange(true)) first_solution_s = SecondsSince(t0);
      });

  std::atomic<int64_t> iterations{0};
  std::atomic<int64_t> after_solution{0};
  const Clock::time_point deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(config.time_limit_s));
  const ob::PlannerTerminationCondition ptc([&] {
    const int64_t n = ++iterations;
    if (config.max_iterations > 0 && n > config.max_iterations) return true;
    if (config.iterations_after_first_solution >= 0 && have_solution &&
        ++after_solution > config.iterations_after_first_solution) {
      return true;
    }
    return Clock::now() >= deadline;
  });

  ob::PlannerPtr planner = internal::MakePlanner(config, problem.si, OmplSeed(seed, 1));
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ptc);
  result.iterations = iterations;
  result.first_solution_time_s = first_solution_s;

  PlanStatus plan_status = PlanStatus::kNoPath;
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    plan_status = PlanStatus::kSolved;
  } else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    plan_status = PlanStatus::kApproximate;
  }
  if (plan_status == PlanStatus::kNoPath || !pdef->hasSolution())
    return finish(PlanStatus::kNoPath);

  auto* solution = pdef->getSolutionPath()->as<og::PathGeometric>();
  og::PathGeometric path(*solution);
  if (config.simplify) internal::SimplifyPath(problem.si, OmplSeed(seed, 2), &path);
  result.waypoints.reserve(path.getStateCount());
  for (size_t i = 0; i < path.getStateCount(); ++i) {
    result.waypoints.push_back(ToVector(path.getState(i)));
  }
  result.length_m = PathLength(result.waypoints);
  double min_clearance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : SamplePath(result.waypoints, 0.05)) {
    min_clearance = std::min(min_clearance, field.Clearance(p));
  }
  result.min_clearance_m = min_clearance;
  return finish(plan_status);
}

std::vector<SphereObstacle> DynamicObstaclesAsSpheres(const geometry::World& world,
                                                      double margin_m) {
  std::vector<SphereObstacle> spheres;
  const auto& obstacles = world.scenario().obstacles();
  for (int i : world.active()) {
    if (!obstacles[i].dynamic) continue;
    spheres.push_back({world.ObstaclePosition(i), obstacles[i].shape.BoundingRadius() + margin_m});
  }
  return spheres;
}

std::vector<SphereObstacle> TracksAsSpheres(const geometry::Scenario& scenario,
                                            const std::vector<geometry::TrackedObstacle>& tracks,
                                            double margin_m) {
  std::vector<SphereObstacle> spheres;
  spheres.reserve(tracks.size());
  const auto& obstacles = scenario.obstacles();
  for (const geometry::TrackedObstacle& track : tracks) {
    spheres.push_back({track.center, obstacles.at(track.obstacle).shape.BoundingRadius() + margin_m});
  }
  return spheres;
}

const core::EnumNames<PlanStatus>& PlanStatusNames() {
  static const core::EnumNames<PlanStatus> names{{PlanStatus::kSolved, "solved"},
                                                 {PlanStatus::kApproximate, "approximate"},
                                                 {PlanStatus::kNoPath, "no_path"},
                                                 {PlanStatus::kInvalidStart, "invalid_start"},
                                                 {PlanStatus::kInvalidGoal, "invalid_goal"}};
  return names;
}

std::string ToString(PlanStatus status) { return PlanStatusNames().ToString(status); }

void SeedOmplGlobalRng(uint32_t seed) { ompl::RNG::setSeed(seed); }

}  // namespace uavnav::planning

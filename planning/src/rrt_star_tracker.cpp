#include "uavnav/planning/rrt_star_tracker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

using Clock = std::chrono::steady_clock;

void Require(bool ok, const std::string& key, const std::string& rule, double value) {
  if (ok) return;
  std::ostringstream what;
  what << rule << ", got " << value;
  throw geometry::ConfigError("RrtStarTrackerConfig", key, what.str());
}

/** Re-throws a nested config's error with the field path of the outer struct. */
void ValidateNested(const PlannerConfig& config, const std::string& name) {
  try {
    config.Validate();
  } catch (const geometry::ConfigError& e) {
    std::string message = e.what();
    const std::string prefix = "PlannerConfig: ";
    if (message.rfind(prefix, 0) == 0) message = message.substr(prefix.size());
    throw geometry::ConfigError("RrtStarTrackerConfig",
                                name + "." + message.substr(0, message.find(':')),
                                message.substr(message.find(':') + 2));
  }
}

double SphereClearance(const Eigen::Vector3d& p, const SphereObstacle& s, double uav_radius) {
  return (p - s.center).norm() - s.radius_m - uav_radius;
}

/** The path from arc length s on: the point at s, then every later waypoint. */
Path PathFrom(const Path& path, double s) {
  Path tail{PathPointAt(path, s)};
  double s0 = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    s0 += (path[i] - path[i - 1]).norm();
    if (s0 > s) tail.push_back(path[i]);
  }
  return tail;
}

// Spacing of the points a shortcut may join, metres, and the least length it must save.
constexpr double kShortcutSpacingM = 1.0;
constexpr double kShortcutGainM = 0.5;

}  // namespace

PlannerConfig DefaultTrackerInitialPlanner() {
  PlannerConfig config;
  config.planner = PlannerType::kRrtStar;
  // Iteration counts, not the clock, so that every run (and every thread) flies the same path;
  // the time limit only guards against a pathological scene. 2000 iterations after the first
  // solution cost 0.1-0.4 s and come within 0-2 % of the length of 100 000 iterations (60-90 s
  // with descents allowed, so that budget always ended on the 5 s guard, at a length that
  // depended on the machine's load).
  config.max_iterations = 100000;  // a first solution can take ~20 000
  config.iterations_after_first_solution = 2000;
  config.time_limit_s = 5.0;
  config.safety_distance_m = 2.5;
  config.monotone_altitude = true;
  return config;
}

PlannerConfig DefaultTrackerReplanner() {
  PlannerConfig config;
  config.planner = PlannerType::kRrtStar;
  // Ends 150 iterations after the first solution, or after 60 000 iterations without one: both
  // counts, so a replan finds the same path on a quiet and on a loaded machine. (A 0.2 s clock
  // ended the searches that find nothing before: after 11 000 to 44 000 iterations depending on
  // the load, so the flight differed.) The clock only guards against a pathological scene: the
  // full budget in a scene with no way through takes 3.6 s here.
  config.max_iterations = 60000;  // of 2941 replans (60 paper_test episodes), solved ones took
                                  // up to 56 000 iterations
  config.time_limit_s = 30.0;
  config.iterations_after_first_solution = 150;
  config.safety_distance_m = 2.5;
  config.monotone_altitude = true;
  return config;
}

void RrtStarTrackerConfig::Validate() const {
  ValidateNested(initial_planner, "initial_planner");
  ValidateNested(replan_planner, "replan_planner");
  limits.Validate("RrtStarTrackerConfig", "limits");
  Require(std::isfinite(lookahead_m) && lookahead_m > 0, "lookahead_m", "must be > 0", lookahead_m);
  Require(std::isfinite(replan_period_s) && replan_period_s > 0, "replan_period_s", "must be > 0",
          replan_period_s);
  Require(std::isfinite(min_replan_interval_s) && min_replan_interval_s >= 0,
          "min_replan_interval_s", "must be >= 0", min_replan_interval_s);
  Require(std::isfinite(failed_replan_interval_s) && failed_replan_interval_s >= 0,
          "failed_replan_interval_s", "must be >= 0", failed_replan_interval_s);
  Require(std::isfinite(dynamic_margin_m) && dynamic_margin_m >= 0, "dynamic_margin_m",
          "must be >= 0", dynamic_margin_m);
  Require(std::isfinite(blocked_horizon_m) && blocked_horizon_m > 0, "blocked_horizon_m",
          "must be > 0", blocked_horizon_m);
  Require(std::isfinite(blocked_check_step_m) && blocked_check_step_m > 0, "blocked_check_step_m",
          "must be > 0", blocked_check_step_m);
  Require(std::isfinite(arrival_gain_per_s) && arrival_gain_per_s > 0, "arrival_gain_per_s",
          "must be > 0", arrival_gain_per_s);
}

struct RrtStarTracker::Impl {
  std::shared_ptr<const geometry::Scenario> scenario;
  RrtStarTrackerConfig config;
  ReferencePlanner initial_planner;
  ReferencePlanner replanner;

  // Static plan cache (same start and goal -> same plan, no planning time).
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> cached_for;
  Path static_path;
  bool static_solved = false;

  // Episode state.
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  Path path;
  double path_length = 0.0;
  double progress_m = 0.0;  // arc length of the UAV's projection on `path`
  double last_replan_t = 0.0;
  double last_shortcut_t = 0.0;
  bool last_replan_failed = false;
  uint32_t replan_count = 0;
  bool reset_called = false;
  RrtStarTrackerStats stats;

  Impl(std::shared_ptr<const geometry::Scenario> s, RrtStarTrackerConfig c)
      : scenario(std::move(s)),
        config(std::move(c)),
        initial_planner(scenario, config.initial_planner),
        replanner(scenario, config.replan_planner) {}

  void SetPath(Path new_path) {
    path = std::move(new_path);
    path_length = PathLength(path);
    progress_m = 0.0;
  }

  // True when a frozen moving obstacle comes within the safety distance of the path at arc
  // length s.
  bool BlockedAt(double s, const std::vector<SphereObstacle>& spheres, double uav_radius) const {
    const Eigen::Vector3d q = PathPointAt(path, s);
    for (const SphereObstacle& sphere : spheres) {
      if (SphereClearance(q, sphere, uav_radius) < config.replan_planner.safety_distance_m) {
        return true;
      }
    }
    return false;
  }

  // True when a frozen moving obstacle comes within the safety distance of the path ahead.
  bool Blocked(const std::vector<SphereObstacle>& spheres, double uav_radius) const {
    if (spheres.empty()) return false;
    const double end = std::min(path_length, progress_m + config.blocked_horizon_m);
    for (double s = progress_m;; s += config.blocked_check_step_m) {
      if (BlockedAt(std::min(s, end), spheres, uav_radius)) return true;
      if (s >= end) return false;
    }
  }

  // Reuses the remaining parts of the current and the static path: the straight connection from
  // p to a later point of either (every kShortcutSpacingM, and the goal), then on along it, when
  // the connection passes the planner's check and that path's next blocked_horizon_m is clear of
  // the frozen obstacles; the shortest such path when it saves over kShortcutGainM. A detour
  // around an obstacle that has moved on returns to the static plan. No planner run.
  bool Shortcut(const Eigen::Vector3d& p, const std::vector<SphereObstacle>& spheres,
                double uav_radius) {
    struct Candidate {
      double length_m;
      const Path* source;
      double s;
    };
    const double remaining = path_length - progress_m;
    std::vector<Candidate> candidates;
    const double static_length = PathLength(static_path);
    const double static_s = ProjectOntoPath(static_path, p, 0.0, static_length);
    for (const auto& [source, from, length] :
         {std::make_tuple(&path, progress_m, path_length),
          std::make_tuple(&static_path, static_s, static_length)}) {
      for (double s = from + kShortcutSpacingM;; s += kShortcutSpacingM) {
        const double at = std::min(s, length);
        const double total = (PathPointAt(*source, at) - p).norm() + length - at;
        if (total < remaining - kShortcutGainM) candidates.push_back({total, source, at});
        if (at >= length) break;
      }
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.length_m < b.length_m; });
    for (const Candidate& c : candidates) {
      Path next = PathFrom(*c.source, c.s);
      next.insert(next.begin(), p);
      // The rest must not be blocked right away (BlockedAt reads `path`: check on a copy).
      const double end = std::min(c.length_m, (next[1] - p).norm() + config.blocked_horizon_m);
      bool clear = true;
      for (double s = (next[1] - p).norm(); s <= end && clear; s += config.blocked_check_step_m) {
        const Eigen::Vector3d q = PathPointAt(next, s);
        for (const SphereObstacle& sphere : spheres) {
          if (SphereClearance(q, sphere, uav_radius) < config.replan_planner.safety_distance_m) {
            clear = false;
            break;
          }
        }
      }
      if (!clear || !replanner.PathValid({p, next[1]}, spheres)) continue;
      SetPath(std::move(next));
      ++stats.shortcuts;
      return true;
    }
    return false;
  }

  // Replans from p; keeps the current path when that fails.
  void Replan(double t, const Eigen::Vector3d& p, std::vector<SphereObstacle> spheres,
              double uav_radius, bool blocked) {
    const Clock::time_point t0 = Clock::now();
    last_replan_t = t;
    ++stats.replans;
    if (blocked) ++stats.blocked_replans;

    PlanQuery query;
    query.start = p;
    // A climbing-only UAV cannot come down: above the goal, aim at the goal's column at the
    // current height.
    const bool climbing_only = config.replan_planner.monotone_altitude;
    query.goal = goal;
    if (climbing_only) query.goal.z() = std::max(goal.z(), p.z());
    query.seed_offset = ++replan_count;
    Path prefix;
    const double safety = config.replan_planner.safety_distance_m;
    if (replanner.Clearance(p) < safety + 0.01) {
      // Inside a static obstacle's planned clearance (a cut corner): start from the lookahead
      // point of the current path, which was planned clear of it.
      query.start = PathPointAt(path, progress_m + config.lookahead_m);
      if (climbing_only) query.start.z() = std::max(query.start.z(), p.z());
      prefix.push_back(p);
    }
    // A moving obstacle whose inflated sphere covers an end point is shrunk to keep it valid.
    for (SphereObstacle& sphere : spheres) {
      for (const Eigen::Vector3d& end : {query.start, query.goal}) {
        const double room = (end - sphere.center).norm() - uav_radius - safety - 0.01;
        sphere.radius_m = std::max(0.0, std::min(sphere.radius_m, room));
      }
    }
    query.extra_obstacles = std::move(spheres);
    std::optional<Path> found;
    if (config.reuse_path && replanner.PathValid({query.start, query.goal}, query.extra_obstacles)) {
      found = Path{query.start, query.goal};
      ++stats.direct_replans;
    }
    if (!found) {
      const PlanResult result = replanner.Plan(query);
      stats.replan_iterations += result.iterations;
      if (result.solved()) found = result.waypoints;
    }
    last_replan_failed = !found;
    if (found) {
      prefix.insert(prefix.end(), found->begin(), found->end());
      SetPath(std::move(prefix));
    } else {
      ++stats.failed_replans;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    stats.replan_time_s += seconds;
    stats.max_replan_time_s = std::max(stats.max_replan_time_s, seconds);
  }
};

RrtStarTracker::RrtStarTracker(std::shared_ptr<const geometry::Scenario> scenario,
                               RrtStarTrackerConfig config) {
  if (!scenario) throw geometry::ConfigError("RrtStarTracker", "scenario", "must not be null");
  config.Validate();
  impl_ = std::make_unique<Impl>(std::move(scenario), std::move(config));
}

RrtStarTracker::~RrtStarTracker() = default;
RrtStarTracker::RrtStarTracker(const RrtStarTracker& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}
RrtStarTracker& RrtStarTracker::operator=(const RrtStarTracker& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
RrtStarTracker::RrtStarTracker(RrtStarTracker&&) noexcept = default;
RrtStarTracker& RrtStarTracker::operator=(RrtStarTracker&&) noexcept = default;

const Path& RrtStarTracker::path() const { return impl_->path; }
double RrtStarTracker::progress_m() const { return impl_->progress_m; }
const Path& RrtStarTracker::static_path() const { return impl_->static_path; }
const RrtStarTrackerStats& RrtStarTracker::stats() const { return impl_->stats; }
const RrtStarTrackerConfig& RrtStarTracker::config() const { return impl_->config; }

void RrtStarTracker::Reset(std::shared_ptr<const geometry::Scenario> scenario,
                           const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  if (!scenario) throw geometry::ConfigError("RrtStarTracker", "scenario", "must not be null");
  Impl& m = *impl_;
  if (scenario != m.scenario) {
    m.scenario = std::move(scenario);
    m.initial_planner = ReferencePlanner(m.scenario, m.config.initial_planner);
    m.replanner = ReferencePlanner(m.scenario, m.config.replan_planner);
    m.cached_for.reset();
  }
  Reset(start, goal);
}

void RrtStarTracker::Reset(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  Impl& m = *impl_;
  if (!m.cached_for || m.cached_for->first != start || m.cached_for->second != goal) {
    PlanQuery query;
    query.start = start;
    query.goal = goal;
    const PlanResult result = m.initial_planner.Plan(query);
    m.static_solved = result.solved();
    m.static_path = m.static_solved ? result.waypoints : Path{start, goal};
    m.cached_for = std::make_pair(start, goal);
  }
  m.goal = goal;
  m.SetPath(m.static_path);
  m.last_replan_t = 0.0;
  m.last_shortcut_t = 0.0;
  m.last_replan_failed = false;
  m.replan_count = 0;
  m.stats = RrtStarTrackerStats{};
  m.stats.initial_plan_solved = m.static_solved;
  m.reset_called = true;
}

Eigen::Vector3d RrtStarTracker::Command(double t, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& v, const geometry::World& world) {
  return Command(t, p, v, world, geometry::TrackAll(world));
}

Eigen::Vector3d RrtStarTracker::Command(double t, const Eigen::Vector3d& p,
                                        const Eigen::Vector3d& /*v*/,
                                        const geometry::World& map,
                                        const std::vector<geometry::TrackedObstacle>& tracks) {
  const geometry::World& world = map;  // the UAV radius and the shapes only
  Impl& m = *impl_;
  const RrtStarTrackerConfig& c = m.config;
  const Clock::time_point t0 = Clock::now();
  if (!m.reset_called) Reset(m.scenario->start(), m.scenario->goal());
  if (!p.allFinite()) return Eigen::Vector3d::Zero();
  if (t < m.last_replan_t || t < m.last_shortcut_t) {
    m.last_replan_t = m.last_shortcut_t = t;  // time went back: a new episode without Reset
  }
  ++m.stats.steps;

  // Progress along the path: the nearest point in a window ahead (never far backwards).
  m.progress_m = ProjectOntoPath(m.path, p, m.progress_m - 0.5, m.progress_m + c.lookahead_m + 3.0);

  const std::vector<SphereObstacle> spheres = TracksAsSpheres(map.scenario(), tracks, c.dynamic_margin_m);
  const bool blocked = m.Blocked(spheres, world.uav_radius());
  if (blocked) ++m.stats.blocked_steps;
  const double since = t - m.last_replan_t;
  const bool replan =
      c.reuse_path
          ? blocked && since >= (m.last_replan_failed ? c.failed_replan_interval_s
                                                      : c.min_replan_interval_s)
          : since >= c.replan_period_s - 1e-9 || (blocked && since >= c.min_replan_interval_s);
  if (replan) {
    m.Replan(t, p, spheres, world.uav_radius(), blocked);
    // A new path starts at the UAV (or just behind it); a kept one keeps its progress.
    if (!c.reuse_path || !m.last_replan_failed) {
      m.progress_m = ProjectOntoPath(m.path, p, 0.0, c.lookahead_m + 3.0);
    }
    m.last_shortcut_t = t;
  } else if (c.reuse_path && !blocked && t - m.last_shortcut_t >= c.replan_period_s - 1e-9) {
    m.last_shortcut_t = t;
    if (m.Shortcut(p, spheres, world.uav_radius())) m.progress_m = 0.0;  // it starts at p
  }

  // Pure pursuit at the speed limits, slowing down only in the last metres to the goal.
  const double remaining = m.path_length - m.progress_m;
  const Eigen::Vector3d target = remaining <= c.lookahead_m
                                     ? m.path.back()
                                     : PathPointAt(m.path, m.progress_m + c.lookahead_m);
  Eigen::Vector3d command = c.limits.FullSpeedAlong(target - p);
  const double to_goal = (m.goal - p).norm();
  const double speed = command.norm();
  if (speed > c.arrival_gain_per_s * to_goal && speed > 0.0) {
    command *= c.arrival_gain_per_s * to_goal / speed;
  }
  m.stats.command_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
  return command;
}

}  // namespace uavnav::planning

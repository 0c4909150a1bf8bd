#include "uavnav/hybrid/guided_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "uavnav/geometry/config_error.h"
#include "uavnav/planning/reference_planner.h"
#include "uavnav/planning/rrt_star_tracker.h"

namespace uavnav::hybrid {

GuidanceConfig GuidanceConfig::For(const EnvConfig& env) {
  GuidanceConfig config;
  config.planner = planning::DefaultTrackerInitialPlanner();
  config.planner.uav_radius_m = env.uav_radius_m;
  // Routes follow the env's vertical envelope: climbing only where it cannot descend.
  config.planner.monotone_altitude = !(env.min_vertical_speed_mps < 0);
  // The RRT* routes (grid_route = false): chosen on the missions_train validation stream (seeds
  // 500000 + i, 300 episodes, with the supervisor; rule: highest success, then fewest safety
  // violations) among look-ahead {3, 5, 8, 12} m and route clearance {2.5, 3.5, 4.5} m: 8 m and
  // 4.5 m; where 4.5 m leaves no route (a narrow passage), the tracker's 2.5 m.
  config.planner.safety_distance_m = 4.5;
  config.fallback_clearance_m = 2.5;
  // The lattice routes and how they are flown: the struct's defaults (guided_controller.h says
  // how they were chosen), at the env's radius and envelope.
  config.grid.uav_radius_m = env.uav_radius_m;
  config.grid.monotone_altitude = config.planner.monotone_altitude;
  return config;
}

void GuidanceConfig::Validate(const std::string& source) const {
  // A finite number > 0 (positive) or >= 0.
  const auto check = [&](const char* field, double value, bool positive) {
    if (!std::isfinite(value) || value < 0 || (positive && !(value > 0))) {
      throw geometry::ConfigError(source, field,
                                  std::string("must be a finite number ") +
                                      (positive ? "> 0" : ">= 0") + ", got " +
                                      std::to_string(value));
    }
  };
  check("lookahead_m", lookahead_m, true);
  check("stall_time_s", stall_time_s, true);
  check("stall_progress_m", stall_progress_m, true);
  check("coarse_above_m", coarse_above_m, true);
  check("coarse_resolution_m", coarse_resolution_m, true);
  check("lookahead_min_m", lookahead_min_m, false);
  check("extend_goal_m", extend_goal_m, false);
  check("extend_clearance_m", extend_clearance_m, false);
  check("stall_avoid_radius_m", stall_avoid_radius_m, false);
  check("keep_clearance_m", keep_clearance_m, false);
  check("keep_rate_per_s", keep_rate_per_s, true);
  check("grid_fallback_clearance_m", grid_fallback_clearance_m, false);
  if (lookahead_min_m > lookahead_m) {
    throw geometry::ConfigError(source, "lookahead_min_m",
                                "must be <= lookahead_m, got " + std::to_string(lookahead_min_m));
  }
  if (grid_route) grid.Validate(source + ": grid");
}

GuidedController::GuidedController(std::unique_ptr<Controller> inner, GuidanceConfig config)
    : inner_(std::move(inner)), config_(std::move(config)), builder_(EnvConfig{}) {
  if (!inner_) throw geometry::ConfigError("GuidedController", "inner", "must not be null");
  config_.Validate();
}

GuidedController::GuidedController(const GuidedController& other)
    : inner_(other.inner_->Clone()),
      config_(other.config_),
      context_(other.context_),
      builder_(other.builder_),
      observation_(other.observation_),
      guided_(other.guided_),
      route_(other.route_),
      route_length_m_(other.route_length_m_),
      goal_(other.goal_),
      goal_clearance_m_(other.goal_clearance_m_),
      static_clearance_m_(other.static_clearance_m_),
      progress_m_(other.progress_m_),
      best_progress_m_(other.best_progress_m_),
      mark_progress_m_(other.mark_progress_m_),
      mark_time_s_(other.mark_time_s_),
      plans_(other.plans_),
      first_route_map_(other.first_route_map_),
      first_route_start_(other.first_route_start_),
      first_route_goal_(other.first_route_goal_),
      first_route_(other.first_route_),
      avoid_(other.avoid_) {}

planning::Path GuidedController::PlanRoute(const geometry::World& map, const Eigen::Vector3d& p) {
  if (config_.grid_route) {
    if (!grid_ || grid_->scenario() != map.scenario_ptr()) {
      planning::GridRouteConfig grid = config_.grid;
      const geometry::Scenario& scenario = map.scenario();
      const Eigen::Vector3d extent = scenario.bounds_max() - scenario.bounds_min();
      if (extent.head<2>().maxCoeff() > config_.coarse_above_m)
        grid.resolution_m = config_.coarse_resolution_m;
      grid_ = std::make_unique<planning::GridRoutePlanner>(map.scenario_ptr(), grid);
      grid_fallback_.reset();
    }
    const auto plan = [&](const planning::GridRoutePlanner& planner) {
      planning::Path route = planner.Plan(p, goal_, avoid_).waypoints;
      // The marks of stalls can close the only way (or hold the start): then without them.
      if (route.empty() && !avoid_.empty()) route = planner.Plan(p, goal_).waypoints;
      return route;
    };
    planning::Path route = plan(*grid_);
    const double fallback = config_.grid_fallback_clearance_m;
    if (route.empty() && fallback > 0 && fallback < grid_->config().safety_distance_m) {
      // No way at the route's clearance: one nearer the obstacles rather than none.
      if (!grid_fallback_) {
        planning::GridRouteConfig near = grid_->config();
        near.safety_distance_m = fallback;
        grid_fallback_ = std::make_unique<planning::GridRoutePlanner>(grid_->WithConfig(near));
      }
      route = plan(*grid_fallback_);
    }
    return route;
  }
  planning::PlannerConfig planner = config_.planner;
  planner.seed += static_cast<uint32_t>(plans_);
  planning::PlanQuery query;
  query.start = p;
  query.goal = goal_;
  planning::PlanResult plan = planning::ReferencePlanner(map.scenario_ptr(), planner).Plan(query);
  if (!plan.solved() && config_.fallback_clearance_m > 0 &&
      config_.fallback_clearance_m < planner.safety_distance_m) {
    planner.safety_distance_m = config_.fallback_clearance_m;
    plan = planning::ReferencePlanner(map.scenario_ptr(), planner).Plan(query);
  }
  if (plan.waypoints.size() >= 2 &&
      (plan.solved() || plan.status == planning::PlanStatus::kApproximate)) {
    return plan.waypoints;
  }
  return {};
}

void GuidedController::Plan(const geometry::World& map, const Eigen::Vector3d& p) {
  planning::Path route = PlanRoute(map, p);
  const bool first = plans_++ == 0;
  if (route.size() >= 2) {
    route_ = std::move(route);
    route_length_m_ = planning::PathLength(route_);
    progress_m_ = best_progress_m_ = mark_progress_m_ = 0.0;
  } else if (first) {
    route_.clear();
    route_length_m_ = 0.0;
    progress_m_ = best_progress_m_ = mark_progress_m_ = 0.0;
  }
  // A failed replan (e.g. a start closer to an obstacle than the planner's safety distance)
  // keeps the route it had.
}

void GuidedController::Reset(const PerceivedState& state, const FlightContext& context,
                             uint64_t seed) {
  context_ = context;
  builder_ = ObservationBuilder(context.config);
  builder_.Reset(*state.map, context);
  observation_.resize(builder_.dim());
  goal_ = state.goal;
  goal_clearance_m_ = state.map ? state.map->MinStaticClearance(goal_)
                                : std::numeric_limits<double>::infinity();
  plans_ = 0;
  avoid_.clear();
  // The first route depends on the map, the start and the goal only (the planner's seed is
  // fixed): a flight of the same mission on the same map (every episode of a fixed scenario, the
  // episodes of one layout) reuses it.
  const std::shared_ptr<const geometry::Scenario>& map = state.map->scenario_ptr();
  if (first_route_map_ == map && first_route_start_ == state.position &&
      first_route_goal_ == goal_) {
    route_ = first_route_;
    route_length_m_ = planning::PathLength(route_);
    progress_m_ = best_progress_m_ = mark_progress_m_ = 0.0;
    plans_ = 1;
  } else {
    Plan(*state.map, state.position);
    first_route_map_ = map;
    first_route_start_ = state.position;
    first_route_goal_ = goal_;
    first_route_ = route_;
  }
  mark_time_s_ = state.time_s;
  guided_ = state;
  if (!route_.empty()) guided_.goal = planning::PathPointAt(route_, config_.lookahead_m);
  builder_.UpdateFrame(guided_);
  inner_->Reset(guided_, context, seed);
}

void GuidedController::Guide(const PerceivedState& s) {
  guided_ = s;
  // The UAV's static clearance, for the look-ahead and the clearance filter alike.
  static_clearance_m_ = s.map && (config_.lookahead_min_m > 0 || config_.keep_clearance_m > 0)
                            ? s.map->MinStaticClearance(s.position)
                            : std::numeric_limits<double>::infinity();
  if (!route_.empty()) {
    progress_m_ = planning::ProjectOntoPath(route_, s.position, progress_m_ - 0.5,
                                            progress_m_ + config_.lookahead_m + 3.0);
    best_progress_m_ = std::max(best_progress_m_, progress_m_);
    if (s.time_s - mark_time_s_ >= config_.stall_time_s) {
      // Stalled (e.g. in a pocket the route did not foresee): a new route from here.
      if (best_progress_m_ - mark_progress_m_ < config_.stall_progress_m) {
        if (config_.grid_route && config_.stall_avoid_radius_m > 0) {
          // Keep the next routes off the point this one could not be flown to (not the goal's, nor
          // the UAV's own neighbourhood).
          const Eigen::Vector3d blocked =
              planning::PathPointAt(route_, progress_m_ + config_.lookahead_m);
          const double radius =
              std::min({config_.stall_avoid_radius_m, (blocked - goal_).norm() - 1.0,
                        (blocked - s.position).norm() - 1.0});
          if (radius > 0) avoid_.push_back({blocked, radius});
        }
        Plan(*s.map, s.position);
      }
      mark_progress_m_ = best_progress_m_;
      mark_time_s_ = s.time_s;
    }
    double lookahead = config_.lookahead_m;
    double clearance = std::numeric_limits<double>::infinity();
    if (config_.lookahead_min_m > 0) {
      clearance = static_clearance_m_;
      lookahead = std::clamp(clearance, config_.lookahead_min_m, config_.lookahead_m);
    }
    if (!route_.empty() && route_length_m_ - progress_m_ > lookahead) {
      guided_.goal = planning::PathPointAt(route_, progress_m_ + lookahead);
      if (config_.extend_goal_m > 0 && clearance >= config_.extend_clearance_m) {
        const Eigen::Vector3d d = guided_.goal - s.position;
        const double n = d.norm();
        const double far = std::min(route_length_m_ - progress_m_, config_.extend_goal_m);
        if (n > 1e-6 && far > n) guided_.goal = s.position + d * (far / n);
      }
    }
  }
  builder_.UpdateFrame(guided_);
  builder_.Write(guided_, &observation_);
}

policy::Action GuidedController::Act(const ControlInput& input) {
  Guide(input.state);
  const policy::Action inner =
      inner_->Act(ControlInput{guided_, input.context, builder_.frame(), observation_});
  if (inner.size() != 3 || !inner.allFinite()) return inner;  // the supervisor's to handle
  const Eigen::Vector3d velocity =
      builder_.frame().ActionToVelocityCommand(input.context.config, Eigen::Vector3f(inner));
  return input.ToAction(KeepClear(velocity));
}

Eigen::Vector3d GuidedController::KeepClear(Eigen::Vector3d v) const {
  const PerceivedState& s = guided_;  // the state of the last Guide
  if (!(config_.keep_clearance_m > 0) || !s.map) return v;
  const geometry::World& map = *s.map;
  const double c = static_clearance_m_;
  // The bound, lowered near a goal that lies nearer to an obstacle: half the way from the goal's
  // clearance, below what the clearance can be on the way in (1-Lipschitz), so the goal stays
  // reachable.
  double keep = std::min(config_.keep_clearance_m,
                         goal_clearance_m_ + 0.5 * (s.position - goal_).norm());
  // Binds only where the allowed fall is below the fastest approach (a lower bound only widens
  // it).
  if (!std::isfinite(c) || config_.keep_rate_per_s * (c - keep) > v.norm()) return v;
  // Nor above the route's own clearance where the UAV is along it (a gap narrower than twice
  // the bound, a route at the fallback clearance).
  if (!route_.empty()) {
    keep = std::min(keep, map.MinStaticClearance(planning::PathPointAt(route_, progress_m_)));
  }
  const double allowed = config_.keep_rate_per_s * (c - keep);
  if (allowed > v.norm()) return v;
  // The clearance's gradient by central differences (1 cm): a unit vector away from the
  // nearest surface, except on a ridge between two.
  constexpr double h = 0.01;
  Eigen::Vector3d n;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[i] = h;
    n[i] = (map.MinStaticClearance(s.position + step) -
            map.MinStaticClearance(s.position - step)) / (2 * h);
  }
  const double norm2 = n.squaredNorm();
  if (!(norm2 > 1e-6)) return v;
  const double rate = n.dot(v);  // dc/dt under v
  if (rate >= -allowed) return v;
  return v + ((-allowed - rate) / norm2) * n;
}

}  // namespace uavnav::hybrid

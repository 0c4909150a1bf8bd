#include "uavnav/ros/navigation_core.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "uavnav/core/config_error.h"
#include "uavnav/ros/input_checks.h"

namespace uavnav::ros {
namespace {

bool Told(const hybrid::SensingUncertainty& u) {
  return u.latency_s > 0 || u.position_noise_m > 0 || u.velocity_noise_mps > 0 ||
         u.obstacle_position_noise_m > 0 || u.obstacle_velocity_noise_mps > 0 ||
         u.response_time_s > 0;
}

std::unique_ptr<hybrid::Controller> Required(std::unique_ptr<hybrid::Controller> controller) {
  if (!controller) throw core::ConfigError("NavigationCore", "controller", "must not be null");
  return controller;
}

std::shared_ptr<const geometry::Scenario> Required(std::shared_ptr<const geometry::Scenario> map) {
  if (!map) throw core::ConfigError("NavigationCore", "map", "must not be null");
  return map;
}

// The command without its outward part on each axis where the UAV is at or past the flight
// volume's bound: the simulator stops the UAV there (kinematics' ClampToVolume), a vehicle does
// not — a supervisor's turn flown at the floor would otherwise take it below the floor.
Eigen::Vector3d KeepInside(const hybrid::FlightVolume& volume, const Eigen::Vector3d& position,
                           Eigen::Vector3d velocity) {
  for (int i = 0; i < 3; ++i) {
    if (position[i] <= volume.min[i]) velocity[i] = std::max(velocity[i], 0.0);
    if (position[i] >= volume.max[i]) velocity[i] = std::min(velocity[i], 0.0);
  }
  return velocity;
}

}  // namespace

const core::EnumNames<NavigationMode>& NavigationModeNames() {
  static const core::EnumNames<NavigationMode> names{
      {NavigationMode::kWaiting, "waiting"},
      {NavigationMode::kPolicy, "policy"},
      {NavigationMode::kEmergency, "emergency_maneuver"},
      {NavigationMode::kHolding, "holding"},
      {NavigationMode::kGoalReached, "goal_reached"}};
  return names;
}

std::string ToString(NavigationMode mode) { return NavigationModeNames().ToString(mode); }

void NavigationConfig::Validate(const std::string& source) const {
  if (frames.map.empty()) throw core::ConfigError(source, "map_frame", "must not be empty");
  if (frames.base.empty()) throw core::ConfigError(source, "base_frame", "must not be empty");
  if (frames.map == frames.base) {
    throw core::ConfigError(source, "base_frame",
                            "must differ from the map frame '" + frames.map + "'");
  }
  watchdog.Validate(source);
  if (!(std::isfinite(goal_altitude_m) && goal_altitude_m >= 0)) {
    throw core::ConfigError(
        source, "goal_altitude",
        "must be a finite number >= 0, got " + core::FormatNumber(goal_altitude_m));
  }
  if (max_obstacle_slots < 1) {
    throw core::ConfigError(source, "max_obstacle_slots",
                            "must be >= 1, got " + std::to_string(max_obstacle_slots));
  }
  const hybrid::SensingUncertainty& u = uncertainty;
  const std::pair<const char*, double> levels[] = {
      {"uncertainty.latency", u.latency_s},
      {"uncertainty.position_noise", u.position_noise_m},
      {"uncertainty.velocity_noise", u.velocity_noise_mps},
      {"uncertainty.obstacle_position_noise", u.obstacle_position_noise_m},
      {"uncertainty.obstacle_velocity_noise", u.obstacle_velocity_noise_mps},
      {"uncertainty.response_time", u.response_time_s}};
  for (const auto& [key, value] : levels) {
    if (!(std::isfinite(value) && value >= 0)) {
      throw core::ConfigError(source, key,
                              "must be a finite number >= 0, got " + core::FormatNumber(value));
    }
  }
}

NavigationCore::NavigationCore(std::shared_ptr<const geometry::Scenario> map,
                               const hybrid::EnvConfig& env,
                               std::unique_ptr<hybrid::Controller> controller,
                               std::optional<hybrid::SupervisorConfig> supervisor,
                               NavigationConfig config)
    : config_((config.Validate(), std::move(config))),
      context_(hybrid::FlightContext::For(env, *Required(map))),
      table_(map, env.uav_radius_m, config_.max_obstacle_slots),
      watchdog_(config_.watchdog),
      stack_(Required(std::move(controller)), std::move(supervisor)) {
  state_.map = &table_.map();
}

std::string NavigationCore::AcceptOdometry(const OdometryInput& odometry) {
  if (std::string problem = OdometryProblem(odometry, config_.frames); !problem.empty()) {
    return problem;
  }
  if (has_odometry_ && !(odometry.stamp_s > odometry_.stamp_s)) {
    return "odometry stamp " + core::FormatNumber(odometry.stamp_s) +
           " s is not newer than the last one (" + core::FormatNumber(odometry_.stamp_s) + " s)";
  }
  odometry_ = odometry;
  odometry_velocity_ = MapVelocity(odometry, config_.frames);
  has_odometry_ = true;
  new_odometry_ = true;
  watchdog_.NoteOdometry(odometry.stamp_s);
  return "";
}

std::string NavigationCore::AcceptObstacles(const ObstacleSnapshot& snapshot) {
  if (std::string problem = SnapshotProblem(snapshot, config_.frames); !problem.empty()) {
    return "obstacles: " + problem;
  }
  const double stamp = SnapshotStamp(snapshot);
  if (table_.has_snapshot() && stamp < table_.stamp_s()) {
    return "obstacles: stamp " + core::FormatNumber(stamp) + " s is older than the last one (" +
           core::FormatNumber(table_.stamp_s()) + " s)";
  }
  // A compacted map renumbers the obstacles: the supervisor forgets what it knew of them.
  if (table_.Update(snapshot) == MapChange::kCompacted && stack_.supervisor()) {
    stack_.supervisor()->Reset();
  }
  state_.map = &table_.map();
  watchdog_.NoteObstacles(stamp);
  return "";
}

std::string NavigationCore::AcceptGoal(const GoalInput& message) {
  GoalInput goal = message;
  if (config_.goal_altitude_m > 0 && std::isfinite(goal.position.z())) {
    goal.position.z() = config_.goal_altitude_m;
  }
  if (std::string problem = GoalProblem(goal, config_.frames, table_.map(), context_.volume);
      !problem.empty()) {
    return problem;
  }
  goal_ = goal.position;
  has_goal_ = true;
  started_ = false;
  reached_ = false;
  ++missions_;
  return "";
}

bool NavigationCore::ReadyToDecide() const {
  if (!new_odometry_) return false;
  if (!config_.synchronous) return true;
  return table_.has_snapshot() && std::abs(table_.stamp_s() - odometry_.stamp_s) < 1e-6;
}

NavigationCommand NavigationCore::Hold(NavigationMode mode, const std::string& reason,
                                       double stamp_s) {
  propose_due_ = true;  // resume with a fresh decision
  NavigationCommand command;
  command.stamp_s = stamp_s;
  command.mode = mode;
  command.reason = reason;
  return command;
}

void NavigationCore::BuildState() {
  state_.time_s = odometry_.stamp_s - mission_start_s_;
  state_.estimated = Told(config_.uncertainty);
  state_.uncertainty = config_.uncertainty;
  state_.position = odometry_.position;
  state_.velocity = odometry_velocity_;
  state_.goal = goal_;
  state_.map = &table_.map();
  table_.TracksAt(odometry_.stamp_s, &state_.tracks);
  hybrid::FillNearest(&state_, hybrid::ReadsRays(context_.config.observation));
  state_.ray_origin = state_.position;
}

NavigationCommand NavigationCore::Decide(double now_s) {
  new_odometry_ = false;
  const double stamp = has_odometry_ ? odometry_.stamp_s : now_s;
  const InputHealth health = watchdog_.Check(now_s);
  if (!has_odometry_) return Hold(NavigationMode::kWaiting, health.reason, stamp);
  if (!has_goal_) return Hold(NavigationMode::kWaiting, "no goal yet", stamp);
  if (!health.fresh) {
    const bool never = config_.watchdog.require_obstacles && !table_.has_snapshot();
    return Hold(never ? NavigationMode::kWaiting : NavigationMode::kHolding, health.reason, stamp);
  }
  if (!started_) mission_start_s_ = odometry_.stamp_s;
  BuildState();
  NavigationCommand command;
  command.stamp_s = stamp;
  command.clearance_m = state_.min_clearance_m;
  command.goal_distance_m = (state_.goal - state_.position).norm();
  command.tracks = static_cast<int>(state_.tracks.size());
  if (reached_ || command.goal_distance_m < context_.config.success_radius_m) {
    reached_ = true;
    command.mode = NavigationMode::kGoalReached;
    return command;
  }
  if (!started_) {
    stack_.Reset(context_, state_, config_.seed);
    started_ = true;
    propose_due_ = true;
  }
  const double interval = context_.config.action_repeat * context_.config.dt;
  if (propose_due_ || state_.time_s - last_proposal_s_ >= interval - 0.5 * context_.config.dt) {
    stack_.Propose(state_);
    last_proposal_s_ = state_.time_s;
    propose_due_ = false;
    command.proposed = true;
  }
  const hybrid::FlightCommand flown = stack_.Supervise(state_);
  stack_.ObserveClearance(state_.min_clearance_m);
  if (!flown.velocity_mps.allFinite()) {
    NavigationCommand hold =
        Hold(NavigationMode::kHolding, "the controller's command is not finite", stamp);
    hold.clearance_m = command.clearance_m;
    hold.goal_distance_m = command.goal_distance_m;
    hold.tracks = command.tracks;
    return hold;
  }
  command.velocity_mps = KeepInside(context_.volume, state_.position, flown.velocity_mps);
  command.decision = flown.decision;
  command.emergency_limits = flown.decision.supervising();
  command.mode = command.emergency_limits ? NavigationMode::kEmergency : NavigationMode::kPolicy;
  return command;
}

std::optional<NavigationCommand> NavigationCore::Watch(double now_s) {
  // In lockstep every command answers one state (the simulator waits for it): a hold of the
  // watchdog's own would be a second answer with the same stamp.
  if (config_.synchronous) return std::nullopt;
  const InputHealth health = watchdog_.Check(now_s);
  if (health.fresh) return std::nullopt;
  const bool never =
      !has_odometry_ || (config_.watchdog.require_obstacles && !table_.has_snapshot());
  return Hold(never ? NavigationMode::kWaiting : NavigationMode::kHolding, health.reason, now_s);
}

}  // namespace uavnav::ros

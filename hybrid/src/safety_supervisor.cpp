#include "uavnav/hybrid/safety_supervisor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "supervisor_internal.h"

namespace uavnav::hybrid {

using internal::Inside;
using internal::kManeuvers;

const core::EnumNames<Maneuver>& ManeuverNames() {
  static const core::EnumNames<Maneuver> names{{Maneuver::kLeftTurn, "left_turn"},
                                               {Maneuver::kRightTurn, "right_turn"},
                                               {Maneuver::kDive, "dive"},
                                               {Maneuver::kTilt, "tilt"},
                                               {Maneuver::kClimb, "climb"}};
  return names;
}

std::string ToString(Maneuver maneuver) { return ManeuverNames().ToString(maneuver); }

const core::EnumNames<Trigger>& TriggerNames() {
  static const core::EnumNames<Trigger> names{{Trigger::kNone, "none"},
                                              {Trigger::kClearance, "clearance"},
                                              {Trigger::kPredicted, "predicted"},
                                              {Trigger::kNonFiniteAction, "non_finite_action"},
                                              {Trigger::kHysteresis, "hysteresis"}};
  return names;
}

std::string ToString(Trigger trigger) { return TriggerNames().ToString(trigger); }

void SupervisorStats::Merge(const SupervisorStats& other) {
  episodes += other.episodes;
  steps += other.steps;
  interventions += other.interventions;
  supervised_steps += other.supervised_steps;
  for (int k = 0; k < kNumManeuvers; ++k) maneuver_steps[k] += other.maneuver_steps[k];
  for (size_t k = 0; k < trigger_steps.size(); ++k) trigger_steps[k] += other.trigger_steps[k];
  fallbacks += other.fallbacks;
  min_clearance_m = std::min(min_clearance_m, other.min_clearance_m);
}

SafetySupervisor::SafetySupervisor(SupervisorConfig config) : config_(config) {
  config_.Validate();
}

void SafetySupervisor::Reset() {
  active_ = false;
  tracks_.clear();
  ++stats_.episodes;
}

Eigen::Vector3d SafetySupervisor::PredictCenter(const UavNavEnv& env, int obstacle,
                                                double dt) const {
  const geometry::World& world = env.world();
  if (config_.prediction == PredictionMode::kOracle) {
    return world.trajectory(obstacle).Position(world.time() + dt);
  }
  return Extrapolate(world.ObstaclePosition(obstacle), world.ObstacleVelocity(obstacle), dt);
}

Eigen::Vector3d SafetySupervisor::Extrapolate(const Eigen::Vector3d& position,
                                              const Eigen::Vector3d& velocity, double dt) {
  return position + dt * velocity;
}

bool SafetySupervisor::PredictPath(const UavNavEnv& env, const Eigen::Vector3d& velocity_command,
                                   int steps, const KinematicLimits& limits,
                                   Eigen::Vector3d* path) const {
  const double dt = env.config().dt;
  const FlightVolume& volume = env.flight_volume();
  FlightVolume unbounded;
  unbounded.min = Eigen::Vector3d::Constant(-1e9);
  unbounded.max = Eigen::Vector3d::Constant(1e9);
  UavState state = env.state();
  bool leaves = false;
  for (int k = 1; k <= steps; ++k) {
    const UavState previous = state;
    state = PredictKinematics(state, velocity_command, limits, volume, dt);
    path[k - 1] = state.position;
    // Where the command would take the UAV without the clamps tells whether it leaves. Both
    // steps do the same arithmetic until a clamp, so a position strictly inside was not
    // clamped and the unclamped one is inside too; only one on the boundary needs the check.
    const bool on_boundary = (state.position.array() == volume.min.array()).any() ||
                             (state.position.array() == volume.max.array()).any();
    if (on_boundary) {
      leaves |= !Inside(volume,
                        PredictKinematics(previous, velocity_command, limits, unbounded, dt).position);
    }
  }
  return leaves;
}

double SafetySupervisor::PredictClearance(const UavNavEnv& env, const Eigen::Vector3d* path,
                                          int steps) const {
  const double dt = env.config().dt;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= steps; ++k) {
    for (int i : nearby_) {
      const double c =
          env.world().ClearanceToAtCenter(i, path[k - 1], PredictCenter(env, i, k * dt)).distance_m;
      best = std::min(best, c);
    }
  }
  return best;
}

Eigen::Vector3d SafetySupervisor::ManeuverCommand(const UavNavEnv& env, Maneuver maneuver) const {
  const bool has_threat = env.num_nearest() > 0;
  const geometry::ObstacleClearance& threat = env.nearest_clearances()[0];
  return ManeuverCommandFrom(env, env.position(), env.velocity(), has_threat, threat.nearest_point,
                             threat.distance_m, maneuver);
}

Eigen::Vector3d SafetySupervisor::ManeuverCommandFrom(const UavNavEnv& env, const Eigen::Vector3d& p,
                                                      const Eigen::Vector3d& velocity,
                                                      bool has_threat,
                                                      const Eigen::Vector3d& threat_point,
                                                      double threat_distance,
                                                      Maneuver maneuver) const {
  // Away from the threat: from the nearest obstacle's nearest surface point to the UAV centre
  // (reversed when the centre itself is inside the obstacle).
  Eigen::Vector3d away = Eigen::Vector3d::UnitZ();
  if (has_threat) {
    const Eigen::Vector3d d = p - threat_point;
    if (d.norm() > 1e-9) {
      away = d.normalized();
      if (threat_distance + env.config().uav_radius_m < 0) away = -away;
    }
  }
  Eigen::Vector3d heading(velocity.x(), velocity.y(), 0.0);
  if (heading.norm() < 0.1)
    heading = Eigen::Vector3d(env.goal().x() - p.x(), env.goal().y() - p.y(), 0);
  heading =
      heading.norm() > 1e-9 ? Eigen::Vector3d(heading.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(heading);
  const double b = config_.retreat_blend;
  Eigen::Vector3d direction = away;
  switch (maneuver) {
    case Maneuver::kLeftTurn:
      direction = left + b * away;
      break;
    case Maneuver::kRightTurn:
      direction = -left + b * away;
      break;
    case Maneuver::kDive:
      direction = -Eigen::Vector3d::UnitZ() + b * away;
      break;
    case Maneuver::kTilt:
      direction = away;
      break;
    case Maneuver::kClimb:
      direction = Eigen::Vector3d::UnitZ() + b * away;
      break;
  }
  if (direction.norm() < 1e-9) direction = away;
  return env.config().emergency_speed_mps * direction.normalized();
}

int SafetySupervisor::ChooseManeuverExhaustive(
    const UavNavEnv& env, const std::array<Eigen::Vector3d, kNumManeuvers>& commands, int steps,
    SupervisorDecision* decision) {
  const geometry::World& world = env.world();
  // Only obstacles that can come near within the horizon take part in the predictions.
  nearby_.clear();
  for (int i : world.active()) {
    if (world.ClearanceTo(i, env.position()).distance_m < config_.prediction_range_m)
      nearby_.push_back(i);
  }
  paths_.resize(steps);
  int best = -1, best_any = -1;
  for (int k = 0; k < kNumManeuvers; ++k) {
    const bool leaves = PredictPath(env, commands[k], steps, env.emergency_limits(), paths_.data());
    decision->predicted_clearance[k] = PredictClearance(env, paths_.data(), steps);
    if (best_any < 0 ||
        decision->predicted_clearance[k] > decision->predicted_clearance[best_any]) {
      best_any = k;
    }
    if (!leaves &&
        (best < 0 || decision->predicted_clearance[k] > decision->predicted_clearance[best])) {
      best = k;
    }
  }
  return best < 0 ? best_any : best;  // every maneuver leaves the flight volume: least bad
}

SupervisorDecision SafetySupervisor::Decide(const UavNavEnv& env,
                                            const Eigen::Ref<const policy::Action>& proposed) {
  if (config_.view == SupervisorView::kEstimate && env.perception().estimated) {
    return DecideOnEstimate(env, proposed);
  }
  SupervisorDecision decision;
  const double safety = env.config().safety_distance_m;
  const double threshold = config_.trigger_ratio * safety;
  const double clearance = env.min_clearance();
  const geometry::World& world = env.world();

  if (proposed.size() != env.action_dim() || !proposed.allFinite()) {
    decision.trigger = Trigger::kNonFiniteAction;
  } else if (clearance < threshold) {
    decision.trigger = Trigger::kClearance;
  } else if (active_ && clearance <= safety) {
    decision.trigger = Trigger::kHysteresis;
  } else {
    // One step of the proposed action, obstacles moved by the prediction model.
    const Eigen::Vector3f clipped = proposed.head<3>().cwiseMax(-1.0f).cwiseMin(1.0f);
    const UavState next =
        PredictKinematics(env.state(), env.ActionToVelocityCommand(clipped), env.policy_limits(),
                          env.flight_volume(), env.config().dt);
    bool below = false;
    if (exhaustive_) {
      double next_clearance = std::numeric_limits<double>::infinity();
      for (int i : world.active()) {
        next_clearance = std::min(
            next_clearance,
            world.ClearanceToAtCenter(i, next.position, PredictCenter(env, i, env.config().dt))
                .distance_m);
      }
      below = next_clearance < threshold;
    } else {
      below = PredictedBelow(env, next.position, threshold);
    }
    if (below) decision.trigger = Trigger::kPredicted;
  }
  if (decision.trigger == Trigger::kNone) {
    active_ = false;
    return decision;
  }
  decision.intervention_started = !active_;
  active_ = true;

  const int steps = std::max(1, static_cast<int>(std::lround(config_.horizon_s / env.config().dt)));
  std::array<Eigen::Vector3d, kNumManeuvers> commands;
  for (int k = 0; k < kNumManeuvers; ++k) commands[k] = ManeuverCommand(env, kManeuvers[k]);
  int best = -1;
  if (exhaustive_) {
    best = ChooseManeuverExhaustive(env, commands, steps, &decision);
  } else {
    FindNearby(env);
    best = ChooseManeuver(env, commands, steps, &decision);
  }
  decision.maneuver = kManeuvers[best];
  decision.velocity_command = commands[best];
  decision.chosen_clearance = decision.predicted_clearance[best];
  decision.fallback = !(decision.chosen_clearance > 0);
  return decision;
}

policy::StepResult SafetySupervisor::Step(UavNavEnv& env,
                                          const Eigen::Ref<const policy::Action>& proposed,
                                          SupervisorDecision* decision_out) {
  // The supervisor decides before every physics substep of the decision (action_repeat).
  const policy::Action held = proposed;
  int interventions = 0;
  bool supervised = false;
  SupervisorDecision reported;
  const UavNavEnv::SubstepHook hook = [&](const UavNavEnv& e, UavNavEnv::SubstepCommand* command) {
    const SupervisorDecision decision = Decide(e, held);
    if (decision.supervising()) {
      command->velocity = decision.velocity_command;
      command->limits = e.emergency_limits();
      supervised = true;
      interventions += decision.intervention_started;
      ++stats_.supervised_steps;
      stats_.interventions += decision.intervention_started;
      ++stats_.maneuver_steps[static_cast<int>(decision.maneuver)];
      ++stats_.trigger_steps[static_cast<int>(decision.trigger)];
      stats_.fallbacks += decision.fallback;
    }
    if (decision.supervising() || !reported.supervising()) reported = decision;
    ++stats_.steps;
    stats_.min_clearance_m = std::min(stats_.min_clearance_m, e.min_clearance());
  };
  policy::StepResult result;
  if (held.size() == env.action_dim() && held.allFinite()) {
    result = env.Step(held, hook);
  } else {
    // Every substep triggers (kNonFiniteAction): the hook replaces this placeholder command.
    result = env.StepVelocityCommand(Eigen::Vector3d::Zero(), env.policy_limits(), hook);
  }
  if (supervised) env.RecordSupervisedStep(interventions);
  stats_.min_clearance_m = std::min(stats_.min_clearance_m, env.min_clearance());
  if (decision_out) *decision_out = reported;
  return result;
}

}  // namespace uavnav::hybrid

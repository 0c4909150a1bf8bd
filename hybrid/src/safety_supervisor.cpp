#include "uavnav/hybrid/safety_supervisor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "supervisor_internal.h"
#include "uavnav/core/demand.h"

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

Eigen::Vector3d ProposedVelocity(const ActionFrame& frame, const EnvConfig& config,
                                 const Eigen::Ref<const policy::Action>& action) {
  if (action.size() != 3 || !action.allFinite()) {
    return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return frame.ActionToVelocityCommand(config, Eigen::Vector3f(action.head<3>()));
}

void SafetySupervisor::Reset() {
  active_ = false;
  tracks_.clear();
  ++stats_.episodes;
}

Eigen::Vector3d SafetySupervisor::PredictCenter(const PerceivedState& state, const Known& obstacle,
                                                double dt) const {
  if (config_.prediction == PredictionMode::kOracle) {
    // Analysis only: the map's true trajectory (the simulator's; a vehicle has none).
    return state.map->trajectory(obstacle.obstacle).Position(state.time_s + dt);
  }
  return Extrapolate(obstacle.center, obstacle.velocity, dt);
}

Eigen::Vector3d SafetySupervisor::Extrapolate(const Eigen::Vector3d& position,
                                              const Eigen::Vector3d& velocity, double dt) {
  return position + dt * velocity;
}

bool SafetySupervisor::PredictPath(const UavState& start, const FlightContext& context,
                                   const Eigen::Vector3d& velocity_command, int steps,
                                   const KinematicLimits& limits, Eigen::Vector3d* path) const {
  const double dt = context.config.dt;
  const FlightVolume& volume = context.volume;
  FlightVolume unbounded;
  unbounded.min = Eigen::Vector3d::Constant(-1e9);
  unbounded.max = Eigen::Vector3d::Constant(1e9);
  UavState state = start;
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

Eigen::Vector3d SafetySupervisor::ManeuverCommand(const PerceivedState& state,
                                                  const FlightContext& context,
                                                  Maneuver maneuver) const {
  const bool has_threat = state.num_closest > 0;
  const PerceivedObstacle& threat = state.closest[0];
  return ManeuverCommandFrom(state, context, state.position, state.velocity, has_threat,
                             threat.nearest_point, threat.distance_m, maneuver);
}

Eigen::Vector3d SafetySupervisor::ManeuverCommandFrom(const PerceivedState& state,
                                                      const FlightContext& context,
                                                      const Eigen::Vector3d& p,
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
      if (threat_distance + context.config.uav_radius_m < 0) away = -away;
    }
  }
  Eigen::Vector3d heading(velocity.x(), velocity.y(), 0.0);
  if (heading.norm() < 0.1)
    heading = Eigen::Vector3d(state.goal.x() - p.x(), state.goal.y() - p.y(), 0);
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
  return context.config.emergency_speed_mps * direction.normalized();
}

int SafetySupervisor::ChooseManeuverExhaustive(
    const PerceivedState& state, const FlightContext& context,
    const std::array<Eigen::Vector3d, kNumManeuvers>& commands, int steps,
    SupervisorDecision* decision) {
  const geometry::World& map = *state.map;
  const double dt = context.config.dt;
  // Only obstacles that can come near within the horizon take part in the predictions.
  nearby_.clear();
  ForEachKnown(state, [&](const Known& q) {
    if (map.ClearanceToAtCenter(q.obstacle, state.position, q.center).distance_m <
        config_.prediction_range_m) {
      nearby_.push_back(q);
    }
  });
  paths_.resize(steps);
  const UavState start{state.position, state.velocity};
  std::array<bool, kNumManeuvers> leaves{};
  for (int k = 0; k < kNumManeuvers; ++k) {
    leaves[k] =
        PredictPath(start, context, commands[k], steps, context.emergency_limits, paths_.data());
    double lowest = std::numeric_limits<double>::infinity();
    for (int n = 1; n <= steps; ++n) {
      for (const Known& q : nearby_) {
        lowest = std::min(lowest, map.ClearanceToAtCenter(q.obstacle, paths_[n - 1],
                                                          PredictCenter(state, q, n * dt))
                                      .distance_m);
      }
    }
    decision->predicted_clearance[k] = lowest;
  }
  return internal::ChooseManeuverFrom(decision->predicted_clearance, leaves);
}

SupervisorDecision SafetySupervisor::Decide(const PerceivedState& state,
                                            const FlightContext& context,
                                            const Eigen::Vector3d& proposed_velocity) {
  UAVNAV_DEMAND(state.map != nullptr, "SafetySupervisor::Decide: the perceived state has no map");
  if (state.estimated) return DecideOnEstimate(state, context, proposed_velocity);
  return DecideOnTruth(state, context, proposed_velocity);
}

SupervisorDecision SafetySupervisor::DecideOnTruth(const PerceivedState& state,
                                                   const FlightContext& context,
                                                   const Eigen::Vector3d& proposed_velocity) {
  SupervisorDecision decision;
  const double safety = context.config.safety_distance_m;
  const double threshold = config_.trigger_ratio * safety;
  const double clearance = state.min_clearance_m;
  const geometry::World& map = *state.map;
  const UavState now{state.position, state.velocity};
  UAVNAV_DEMAND(state.tracks_range_m >= TrackRange(state.velocity, context, map.max_speed_bound()),
                "SafetySupervisor::Decide: the state's tracks do not reach TrackRange");

  if (!proposed_velocity.allFinite()) {
    decision.trigger = Trigger::kNonFiniteAction;
  } else if (clearance < threshold) {
    decision.trigger = Trigger::kClearance;
  } else if (active_ && clearance <= safety) {
    decision.trigger = Trigger::kHysteresis;
  } else {
    // One step of the proposed command, obstacles moved by the prediction model.
    const UavState next = PredictKinematics(now, proposed_velocity, context.policy_limits,
                                            context.volume, context.config.dt);
    bool below = false;
    if (exhaustive_) {
      double next_clearance = std::numeric_limits<double>::infinity();
      ForEachKnown(state, [&](const Known& q) {
        next_clearance = std::min(
            next_clearance,
            map.ClearanceToAtCenter(q.obstacle, next.position,
                                    PredictCenter(state, q, context.config.dt))
                .distance_m);
      });
      below = next_clearance < threshold;
    } else {
      below = PredictedBelow(state, context, next.position, threshold);
    }
    if (below) decision.trigger = Trigger::kPredicted;
  }
  if (decision.trigger == Trigger::kNone) {
    active_ = false;
    return decision;
  }
  decision.intervention_started = !active_;
  active_ = true;

  const int steps =
      std::max(1, static_cast<int>(std::lround(config_.horizon_s / context.config.dt)));
  std::array<Eigen::Vector3d, kNumManeuvers> commands;
  for (int k = 0; k < kNumManeuvers; ++k) commands[k] = ManeuverCommand(state, context, kManeuvers[k]);
  int best = -1;
  if (exhaustive_) {
    best = ChooseManeuverExhaustive(state, context, commands, steps, &decision);
  } else {
    FindNearby(state);
    best = ChooseManeuver(state, context, commands, steps, &decision);
  }
  decision.maneuver = kManeuvers[best];
  decision.velocity_command = commands[best];
  decision.chosen_clearance = decision.predicted_clearance[best];
  decision.fallback = !(decision.chosen_clearance > 0);
  return decision;
}

SupervisorDecision SafetySupervisor::Supervise(const PerceivedState& state,
                                               const FlightContext& context,
                                               const Eigen::Vector3d& proposed_velocity) {
  const SupervisorDecision decision = Decide(state, context, proposed_velocity);
  if (decision.supervising()) {
    ++stats_.supervised_steps;
    stats_.interventions += decision.intervention_started;
    ++stats_.maneuver_steps[static_cast<int>(decision.maneuver)];
    ++stats_.trigger_steps[static_cast<int>(decision.trigger)];
    stats_.fallbacks += decision.fallback;
  }
  ++stats_.steps;
  return decision;
}

void SafetySupervisor::ObserveClearance(double clearance_m) {
  stats_.min_clearance_m = std::min(stats_.min_clearance_m, clearance_m);
}

}  // namespace uavnav::hybrid

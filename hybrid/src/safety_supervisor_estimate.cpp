// The safety supervisor on the estimate (DESIGN §12): what it would have on a real UAV.
//
// It reads the PerceivedState (the estimate the policy reads), never the truth, and:
//  - compensates the latency it is told: the UAV and every obstacle moved forward by
//    latency · dt at their estimated velocities;
//  - keeps a track per obstacle: a lost one coasts at its last velocity from where it was last
//    seen (a real tracker's prediction), its uncertainty growing with the time since;
//  - inflates every clearance by a margin for what it cannot know: twice the per-axis σ of the
//    relative position (own and obstacle noise, plus the velocity noise times the time it
//    extrapolates), and the distance the UAV covers before a lagging velocity loop answers
//    (τ · |v|);
//  - predicts its own motion with the lag it is told (not the wind or the gain error: unknown).
// The trigger, the hysteresis and the choice of maneuver are those of Decide; collisions are
// still judged by the env on the true state.
#include <algorithm>
#include <cmath>
#include <limits>

#include "supervisor_internal.h"
#include "uavnav/hybrid/safety_supervisor.h"

namespace uavnav::hybrid {

using internal::Inside;
using internal::kManeuvers;

SupervisorDecision SafetySupervisor::DecideOnEstimate(const PerceivedState& state,
                                                      const FlightContext& context,
                                                      const Eigen::Vector3d& proposed_velocity) {
  const SensingUncertainty& told_level = state.uncertainty;
  const geometry::World& world = *state.map;  // shapes and the static map only
  const double dt = context.config.dt;
  const double now = state.time_s;
  const double latency_s = told_level.latency_s;

  // Own state now: the estimate moved on by the latency.
  UavState self;
  self.position = state.position + latency_s * state.velocity;
  self.velocity = state.velocity;
  // The tracks: the map's static obstacles exact, tracked ones refreshed where seen, coasting
  // where lost.
  const auto& obstacles = world.scenario().obstacles();
  tracks_.resize(obstacles.size());
  for (int i : world.active()) {
    if (!obstacles[i].dynamic) {
      tracks_[i] = {true, world.ObstaclePosition(i), Eigen::Vector3d::Zero(), now - latency_s};
    }
  }
  for (const geometry::TrackedObstacle& q : state.tracks) {
    tracks_.at(q.obstacle) = {true, q.center, q.velocity, now - q.age_s};
  }
  const double lag_m = told_level.response_time_s * self.velocity.norm();
  believed_.clear();
  for (int i : world.active()) {
    const Track& t = tracks_[i];
    if (!t.known) continue;  // never seen yet: nothing to go on
    const double age = now - t.seen_at_s;
    const bool moving = obstacles[i].dynamic;
    const double obstacle_sigma =
        moving ? told_level.obstacle_position_noise_m + age * told_level.obstacle_velocity_noise_mps
               : 0.0;
    const double own_sigma =
        told_level.position_noise_m + latency_s * told_level.velocity_noise_mps;
    Believed b;
    b.obstacle = i;
    b.center = t.center + age * t.velocity;
    b.velocity = t.velocity;
    b.margin_m = 2.0 * std::hypot(own_sigma, obstacle_sigma) + lag_m;
    believed_.push_back(b);
  }
  // Clearance to every believed obstacle after `ahead` seconds, minus its margin.
  const auto clearance = [&](const Believed& b, const Eigen::Vector3d& p, double ahead) {
    return world.ClearanceToAtCenter(b.obstacle, p, b.center + ahead * b.velocity).distance_m -
           b.margin_m;
  };

  SupervisorDecision decision;
  const double safety = context.config.safety_distance_m;
  const double threshold = config_.trigger_ratio * safety;
  double current = std::numeric_limits<double>::infinity();
  const Believed* threat = nullptr;
  geometry::ObstacleClearance threat_clearance;
  for (const Believed& b : believed_) {
    const geometry::ObstacleClearance c =
        world.ClearanceToAtCenter(b.obstacle, self.position, b.center);
    if (c.distance_m - b.margin_m < current) {
      current = c.distance_m - b.margin_m;
      threat = &b;
      threat_clearance = c;
    }
  }
  VehicleResponse told;
  told.time_constant_s = told_level.response_time_s;
  if (!proposed_velocity.allFinite()) {
    decision.trigger = Trigger::kNonFiniteAction;
  } else if (current < threshold) {
    decision.trigger = Trigger::kClearance;
  } else if (active_ && current <= safety) {
    decision.trigger = Trigger::kHysteresis;
  } else {
    const UavState next =
        PredictKinematics(self, proposed_velocity, context.policy_limits, context.volume, dt, told);
    double next_clearance = std::numeric_limits<double>::infinity();
    for (const Believed& b : believed_)
      next_clearance = std::min(next_clearance, clearance(b, next.position, dt));
    if (next_clearance < threshold) decision.trigger = Trigger::kPredicted;
  }
  if (decision.trigger == Trigger::kNone) {
    active_ = false;
    return decision;
  }
  decision.intervention_started = !active_;
  active_ = true;

  // Predictions over the horizon, against the believed obstacles within prediction range.
  std::vector<const Believed*> nearby;
  for (const Believed& b : believed_) {
    if (clearance(b, self.position, 0.0) < config_.prediction_range_m) nearby.push_back(&b);
  }
  const int steps = std::max(1, static_cast<int>(std::lround(config_.horizon_s / dt)));
  const KinematicLimits& limits = context.emergency_limits;
  const FlightVolume& volume = context.volume;
  FlightVolume unbounded;
  unbounded.min = Eigen::Vector3d::Constant(-1e9);
  unbounded.max = Eigen::Vector3d::Constant(1e9);
  std::array<bool, kNumManeuvers> leaves{};
  std::array<Eigen::Vector3d, kNumManeuvers> commands;
  for (int k = 0; k < kNumManeuvers; ++k) {
    commands[k] = ManeuverCommandFrom(state, context, self.position, self.velocity,
                                      threat != nullptr, threat_clearance.nearest_point,
                                      threat_clearance.distance_m, kManeuvers[k]);
    UavState predicted = self;
    double worst = std::numeric_limits<double>::infinity();
    for (int n = 1; n <= steps; ++n) {
      leaves[k] |= !Inside(
          volume, PredictKinematics(predicted, commands[k], limits, unbounded, dt, told).position);
      predicted = PredictKinematics(predicted, commands[k], limits, volume, dt, told);
      for (const Believed* b : nearby)
        worst = std::min(worst, clearance(*b, predicted.position, n * dt));
    }
    decision.predicted_clearance[k] = worst;
  }
  const int best = internal::ChooseManeuverFrom(decision.predicted_clearance, leaves);
  decision.maneuver = kManeuvers[best];
  decision.velocity_command = commands[best];
  decision.chosen_clearance = decision.predicted_clearance[best];
  decision.fallback = !(decision.chosen_clearance > 0);
  return decision;
}

}  // namespace uavnav::hybrid

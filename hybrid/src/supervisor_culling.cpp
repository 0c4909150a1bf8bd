// The safety supervisor's culled predictions (SafetySupervisor's class comment): the decisions
// of computing every clearance, with exact queries only where a bound cannot settle them.
#include <algorithm>
#include <cmath>
#include <limits>

#include "supervisor_internal.h"
#include "uavnav/hybrid/safety_supervisor.h"

namespace uavnav::hybrid {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Rounding of the clearances the Lipschitz bounds start from (the World's bounds carry theirs).
constexpr double kPredictionSlackM = 1e-6;

// Index of the smallest of values[0..n) that is below `limit`, or -1.
int SmallestBelow(const double* values, int n, double limit) {
  int best = -1;
  for (int k = 0; k < n; ++k) {
    if (values[k] < limit && (best < 0 || values[k] < values[best])) best = k;
  }
  return best;
}

}  // namespace

double SafetySupervisor::TrackRange(const Eigen::Vector3d& velocity, const FlightContext& context,
                                    double obstacle_speed_bound_mps) const {
  if (exhaustive_) return kInf;
  // PredictKinematics moves each velocity axis toward the (clamped) command, never past it:
  // the next position is at most one step of max(|v|, the policy's limit) per axis away.
  const planning::VelocityLimits& limits = context.policy_limits.velocity;
  const Eigen::Vector3d axis_limit(limits.max_horizontal_speed_mps,
                                   limits.max_horizontal_speed_mps,
                                   std::max(-limits.min_vertical_speed_mps,
                                            limits.max_vertical_speed_mps));
  const double dt = context.config.dt;
  const double step = dt * velocity.cwiseAbs().cwiseMax(axis_limit).norm();
  // A track left out has clearance ≥ the range now, so ≥ the range less both steps at the
  // predicted position (clearance is 1-Lipschitz in the UAV-to-centre vector): no trigger.
  const double trigger_reach = config_.trigger_ratio * context.config.safety_distance_m + step +
                               dt * obstacle_speed_bound_mps + 4 * kPredictionSlackM;
  return std::max(config_.prediction_range_m, trigger_reach);
}

bool SafetySupervisor::PredictedBelow(const PerceivedState& state, const FlightContext& context,
                                      const Eigen::Vector3d& next, double threshold) const {
  const geometry::World& map = *state.map;
  const double dt = context.config.dt;
  const bool oracle = config_.prediction == PredictionMode::kOracle;
  // How far an obstacle's predicted centre can be from where it is now: its tracked velocity
  // over dt (the oracle: the map's trajectory speed bound).
  double max_speed = 0.0;
  if (oracle) {
    max_speed = map.max_speed_bound();
  } else {
    for (const geometry::TrackedObstacle& t : state.tracks) {
      max_speed = std::max(max_speed, t.velocity.norm());
    }
  }
  // An obstacle's predicted clearance is at least its clearance now less how far the UAV and
  // the obstacle can move in dt: clearance is 1-Lipschitz in the UAV-to-centre vector. The
  // state lists its nearest obstacles exactly; every other one is at least as far as the last.
  const double reach = (next - state.position).norm() + dt * max_speed + 2 * kPredictionSlackM;
  const int listed = state.num_closest;
  const auto& nearest = state.closest;
  const auto below = [&](const Known& q) {
    const Eigen::Vector3d center = PredictCenter(state, q, dt);
    if (map.TightClearanceLowerBound(q.obstacle, next, center) >= threshold) return false;
    return map.ClearanceToAtCenter(q.obstacle, next, center).distance_m < threshold;
  };
  for (int k = 0; k < listed; ++k) {
    if (nearest[k].distance_m - reach < threshold &&
        below(Known{nearest[k].obstacle, nearest[k].center, nearest[k].velocity})) {
      return true;
    }
  }
  if (listed < kObservedObstacles || nearest[listed - 1].distance_m - reach >= threshold) {
    return false;  // every known obstacle is listed, or the others are too far
  }
  bool found = false;
  // Static obstacles of bound ≥ threshold + slack are skipped below: only nearer ones visited.
  ForEachKnownNear(state, next, threshold + 2 * kPredictionSlackM, [&](const Known& q) {
    if (found) return;
    for (int k = 0; k < listed; ++k) {
      if (nearest[k].obstacle == q.obstacle) return;
    }
    // A bound at its centre now, less its displacement (the oracle: its whole path's sphere).
    const double bound = oracle ? map.SweepLowerBound(q.obstacle, next, 0.0)
                                : map.ClearanceLowerBound(q.obstacle, next, q.center) -
                                      dt * q.velocity.norm() - kPredictionSlackM;
    if (bound >= threshold) return;
    found = below(q);
  });
  return found;
}

void SafetySupervisor::FindNearby(const PerceivedState& state) {
  const geometry::World& map = *state.map;
  const Eigen::Vector3d& p = state.position;
  const double range = config_.prediction_range_m;
  nearby_.clear();
  nearby_bounds_.clear();
  // Beyond the state's nearest obstacles, every one is at least as far as the last of them.
  const int listed = state.num_closest;
  const bool others_far =
      listed < kObservedObstacles || state.closest[listed - 1].distance_m >= range;
  ForEachKnownNear(state, p, range, [&](const Known& q) {
    if (others_far) {
      bool is_listed = false;
      for (int k = 0; k < listed; ++k) is_listed |= state.closest[k].obstacle == q.obstacle;
      if (!is_listed) return;
    }
    if (map.ClearanceLowerBound(q.obstacle, p, q.center) >= range) return;
    const double lower = map.TightClearanceLowerBound(q.obstacle, p, q.center);
    if (lower >= range) return;
    // Near for sure below the upper bound; otherwise the exact clearance decides.
    if (!(map.ClearanceUpperBound(q.obstacle, p, q.center) < range) &&
        !(map.ClearanceToAtCenter(q.obstacle, p, q.center).distance_m < range)) {
      return;
    }
    nearby_.push_back(q);
    nearby_bounds_.push_back(lower);
  });
}

int SafetySupervisor::ChooseManeuver(const PerceivedState& state, const FlightContext& context,
                                     const std::array<Eigen::Vector3d, kNumManeuvers>& commands,
                                     int steps, SupervisorDecision* decision) {
  const double dt = context.config.dt;
  const size_t n = nearby_.size();
  // The obstacles' predicted centres, once for every maneuver, and how far each moves.
  predicted_centers_.resize(static_cast<size_t>(steps) * n);
  nearby_drifts_.assign(n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector3d c = PredictCenter(state, nearby_[j], k * dt);
      predicted_centers_[j * static_cast<size_t>(steps) + (k - 1)] = c;
      nearby_drifts_[j] = std::max(nearby_drifts_[j], (c - nearby_[j].center).norm());
    }
  }
  // Every maneuver's path (needed to know which stay inside) and its largest displacement.
  const UavState start{state.position, state.velocity};
  paths_.resize(static_cast<size_t>(kNumManeuvers) * steps);
  std::array<bool, kNumManeuvers> leaves{};
  bool any_inside = false;
  for (int m = 0; m < kNumManeuvers; ++m) {
    Eigen::Vector3d* path = paths_.data() + static_cast<size_t>(m) * steps;
    leaves[m] = PredictPath(start, context, commands[m], steps, context.emergency_limits, path);
    any_inside |= !leaves[m];
    path_drifts_[m] = 0.0;
    for (int k = 0; k < steps; ++k) {
      path_drifts_[m] = std::max(path_drifts_[m], (path[k] - state.position).norm());
    }
  }
  // internal::ChooseManeuverFrom's choice: the first largest predicted clearance among the
  // maneuvers that stay inside (all of them when none does), then, only when that one keeps no
  // positive clearance, those that leave, which must beat it; one that falls to the best so far
  // stops early.
  int best = -1;
  const auto predict = [&](int m) {
    const double to_beat = best < 0 ? -kInf : decision->predicted_clearance[best];
    decision->predicted_clearance[m] = PathClearance(state, m, steps, to_beat);
    if (best < 0 || decision->predicted_clearance[m] > decision->predicted_clearance[best]) {
      best = m;
    }
  };
  for (int m = 0; m < kNumManeuvers; ++m) {
    if (!any_inside || !leaves[m]) predict(m);
  }
  if (!any_inside) return best;
  const bool inside_keeps_clearance = decision->predicted_clearance[best] > 0;
  for (int m = 0; m < kNumManeuvers; ++m) {
    if (!leaves[m]) continue;
    if (inside_keeps_clearance) {
      decision->predicted_clearance[m] = std::numeric_limits<double>::quiet_NaN();
    } else {
      predict(m);
    }
  }
  return best;
}

double SafetySupervisor::PathClearance(const PerceivedState& state, int m, int steps,
                                       double to_beat) {
  const geometry::World& map = *state.map;
  const int n = static_cast<int>(nearby_.size());
  const Eigen::Vector3d* path = paths_.data() + static_cast<size_t>(m) * steps;
  // scratch: [0, n) the obstacles' bounds over the whole horizon (the bound now less both
  // displacements: the bound is 1-Lipschitz in the UAV-to-centre vector), [n, n + steps) one
  // obstacle's bounds per step.
  scratch_bounds_.resize(static_cast<size_t>(n + steps));
  double* horizon = scratch_bounds_.data();
  double* per_step = horizon + n;
  for (int j = 0; j < n; ++j) horizon[j] = nearby_bounds_[j] - path_drifts_[m] - nearby_drifts_[j];
  double lowest = kInf;
  // Obstacles and then their steps smallest bound first, while a bound is below the lowest
  // clearance found.
  for (int j; (j = SmallestBelow(horizon, n, lowest)) >= 0;) {
    horizon[j] = kInf;
    const int i = nearby_[j].obstacle;
    const Eigen::Vector3d* centers = predicted_centers_.data() + static_cast<size_t>(j) * steps;
    for (int k = 0; k < steps; ++k) {
      per_step[k] = map.TightClearanceLowerBound(i, path[k], centers[k]);
    }
    for (int k; (k = SmallestBelow(per_step, steps, lowest)) >= 0;) {
      per_step[k] = kInf;
      lowest = std::min(lowest, map.ClearanceToAtCenter(i, path[k], centers[k]).distance_m);
      if (lowest <= to_beat) return lowest;  // cannot win: stop
    }
  }
  return lowest;
}

}  // namespace uavnav::hybrid

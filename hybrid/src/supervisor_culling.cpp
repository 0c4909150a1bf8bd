// The safety supervisor's culled predictions (SafetySupervisor's class comment): the decisions
// of computing every clearance, with exact queries only where a bound cannot settle them.
#include <algorithm>
#include <cmath>
#include <limits>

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

bool SafetySupervisor::PredictedBelow(const UavNavEnv& env, const Eigen::Vector3d& next,
                                      double threshold) const {
  const geometry::World& world = env.world();
  const double dt = env.config().dt;
  // An obstacle's predicted clearance is at least its clearance now less how far the UAV and
  // (by either prediction model) the obstacle can move in dt: clearance is 1-Lipschitz in the
  // UAV-to-centre vector. The env knows its nearest obstacles' clearances exactly; every other
  // one is at least as far as the last of them.
  const double reach = (next - env.position()).norm() + dt * world.max_speed_bound() +
                       2 * kPredictionSlackM;
  const int listed = env.num_nearest();
  const auto& nearest = env.nearest_clearances();
  const auto below = [&](int i) {
    const Eigen::Vector3d center = PredictCenter(env, i, dt);
    if (world.TightClearanceLowerBound(i, next, center) >= threshold) return false;
    return world.ClearanceToAtCenter(i, next, center).distance_m < threshold;
  };
  for (int k = 0; k < listed; ++k) {
    if (nearest[k].distance_m - reach < threshold && below(nearest[k].obstacle)) return true;
  }
  if (listed < UavNavEnv::kNearestObstacles || nearest[listed - 1].distance_m - reach >= threshold) {
    return false;  // every active obstacle is listed, or the others are too far
  }
  const double extrapolation = config_.prediction == PredictionMode::kOracle ? 0.0 : dt;
  for (int i : world.active()) {
    bool is_listed = false;
    for (int k = 0; k < listed; ++k) is_listed |= nearest[k].obstacle == i;
    if (is_listed || world.SweepLowerBound(i, next, extrapolation) >= threshold) continue;
    if (below(i)) return true;
  }
  return false;
}

void SafetySupervisor::FindNearby(const UavNavEnv& env) {
  const geometry::World& world = env.world();
  const Eigen::Vector3d& p = env.position();
  const double range = config_.prediction_range_m;
  nearby_.clear();
  nearby_centers_.clear();
  nearby_bounds_.clear();
  // Beyond the env's nearest obstacles, every one is at least as far as the last of them.
  const int listed = env.num_nearest();
  const bool others_far = listed < UavNavEnv::kNearestObstacles ||
                          env.nearest_clearances()[listed - 1].distance_m >= range;
  for (int i : world.active()) {
    if (others_far) {
      bool is_listed = false;
      for (int k = 0; k < listed; ++k) is_listed |= env.nearest_clearances()[k].obstacle == i;
      if (!is_listed) continue;
    }
    if (world.SweepLowerBound(i, p, 0.0) >= range) continue;
    const Eigen::Vector3d center = world.ObstaclePosition(i);
    const double lower = world.TightClearanceLowerBound(i, p, center);
    if (lower >= range) continue;
    // Near for sure below the upper bound; otherwise the exact clearance decides.
    if (!(world.ClearanceUpperBound(i, p, center) < range) &&
        !(world.ClearanceTo(i, p).distance_m < range)) {
      continue;
    }
    nearby_.push_back(i);
    nearby_centers_.push_back(center);
    nearby_bounds_.push_back(lower);
  }
}

int SafetySupervisor::ChooseManeuver(const UavNavEnv& env,
                                     const std::array<Eigen::Vector3d, kNumManeuvers>& commands,
                                     int steps, SupervisorDecision* decision) {
  const geometry::World& world = env.world();
  const double dt = env.config().dt;
  const size_t n = nearby_.size();
  // The obstacles' predicted centres, once for every maneuver, and how far each moves.
  predicted_centers_.resize(static_cast<size_t>(steps) * n);
  nearby_drifts_.assign(n, 0.0);
  for (size_t j = 0; j < n; ++j) {
    const int i = nearby_[j];
    const bool oracle = config_.prediction == PredictionMode::kOracle;
    const Eigen::Vector3d velocity = oracle ? Eigen::Vector3d::Zero() : world.ObstacleVelocity(i);
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector3d c = oracle ? PredictCenter(env, i, k * dt)
                                       : Extrapolate(nearby_centers_[j], velocity, k * dt);
      predicted_centers_[j * static_cast<size_t>(steps) + (k - 1)] = c;
      nearby_drifts_[j] = std::max(nearby_drifts_[j], (c - nearby_centers_[j]).norm());
    }
  }
  // Every maneuver's path (needed to know which stay inside) and its largest displacement.
  paths_.resize(static_cast<size_t>(kNumManeuvers) * steps);
  std::array<bool, kNumManeuvers> leaves{};
  bool any_inside = false;
  for (int m = 0; m < kNumManeuvers; ++m) {
    Eigen::Vector3d* path = paths_.data() + static_cast<size_t>(m) * steps;
    leaves[m] = PredictPath(env, commands[m], steps, env.emergency_limits(), path);
    any_inside |= !leaves[m];
    path_drifts_[m] = 0.0;
    for (int k = 0; k < steps; ++k) {
      path_drifts_[m] = std::max(path_drifts_[m], (path[k] - env.position()).norm());
    }
  }
  // The first largest predicted clearance among the maneuvers that stay inside (all of them
  // when none does); one that falls to the best so far stops early.
  int best = -1;
  for (int m = 0; m < kNumManeuvers; ++m) {
    if (any_inside && leaves[m]) {
      decision->predicted_clearance[m] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    const double to_beat = best < 0 ? -kInf : decision->predicted_clearance[best];
    decision->predicted_clearance[m] = PathClearance(env, m, steps, to_beat);
    if (best < 0 || decision->predicted_clearance[m] > decision->predicted_clearance[best]) {
      best = m;
    }
  }
  return best;
}

double SafetySupervisor::PathClearance(const UavNavEnv& env, int m, int steps, double to_beat) {
  const geometry::World& world = env.world();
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
    const int i = nearby_[j];
    const Eigen::Vector3d* centers = predicted_centers_.data() + static_cast<size_t>(j) * steps;
    for (int k = 0; k < steps; ++k) {
      per_step[k] = world.TightClearanceLowerBound(i, path[k], centers[k]);
    }
    for (int k; (k = SmallestBelow(per_step, steps, lowest)) >= 0;) {
      per_step[k] = kInf;
      lowest = std::min(lowest, world.ClearanceToAtCenter(i, path[k], centers[k]).distance_m);
      if (lowest <= to_beat) return lowest;  // cannot win: stop
    }
  }
  return lowest;
}

}  // namespace uavnav::hybrid

#pragma once
/**
 * @file
 * The safety supervisor: emergency maneuvers under 80 % of the safety distance.
 */

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "uavnav/core/enum_names.h"
#include "uavnav/hybrid/perceived_state.h"
#include "uavnav/hybrid/supervisor_config.h"
#include "uavnav/policy/environment.h"

namespace uavnav::hybrid {

/** The preset emergency maneuvers of paper §3.2. */
enum class Maneuver { kLeftTurn, kRightTurn, kDive, kTilt, kClimb };
/** Number of Maneuver values. */
constexpr int kNumManeuvers = 5;
/** The maneuver names of outputs: "left_turn", "right_turn", "dive", "tilt", "climb". */
const core::EnumNames<Maneuver>& ManeuverNames();
/** "left_turn", "right_turn", "dive", "tilt", "climb". */
std::string ToString(Maneuver maneuver);

/** Why the supervisor is in control this step. */
enum class Trigger {
  kNone,             ///< not supervising: the controller's action was flown
  kClearance,        ///< current clearance below trigger_ratio × safety distance
  kPredicted,        ///< the proposed action's next-step clearance would be below that
  kNonFiniteAction,  ///< the proposed action had a NaN or Inf
  kHysteresis,       ///< still below the safety distance since an earlier trigger
};
/** The trigger names of outputs: "none", "clearance", "predicted", "non_finite_action", "hysteresis". */
const core::EnumNames<Trigger>& TriggerNames();
/** "none", "clearance", "predicted", "non_finite_action", "hysteresis". */
std::string ToString(Trigger trigger);

/** What the supervisor decided for one step. */
struct SupervisorDecision {
  /** kNone when the proposed action is flown unchanged. */
  Trigger trigger = Trigger::kNone;
  /** The chosen maneuver (meaningful when trigger != kNone). */
  Maneuver maneuver = Maneuver::kTilt;
  /** Its velocity command (emergency limits), m/s. */
  Eigen::Vector3d velocity_command = Eigen::Vector3d::Zero();
  /**
   * Predicted minimum clearance over the horizon of every maneuver, metres: exact for the
   * chosen one. A maneuver whose prediction fell to the best one's so far stops there (it
   * cannot win) and reports the value reached, between its exact one and the chosen one's; a
   * maneuver that would leave the flight volume while another would not and keeps a positive
   * clearance is not predicted (NaN). With SafetySupervisor::set_exhaustive, every entry is
   * exact.
   */
  std::array<double, kNumManeuvers> predicted_clearance{};
  /** The chosen maneuver's predicted minimum clearance, metres. */
  double chosen_clearance = 0.0;
  /** No maneuver was predicted to keep clearance > 0. */
  bool fallback = false;
  /** First step of a takeover. */
  bool intervention_started = false;
  /** Whether the supervisor flies this step. */
  bool supervising() const { return trigger != Trigger::kNone; }
};

/** Counts over the episodes since the last ResetStats(). */
struct SupervisorStats {
  /** Episodes (Reset() calls). */
  int episodes = 0;
  /** Physics substeps decided (supervised or not). */
  int steps = 0;
  /** Takeovers: substeps on which an intervention started. */
  int interventions = 0;
  /** Substeps the supervisor flew. */
  int supervised_steps = 0;
  /** Supervised steps per maneuver, indexed by Maneuver. */
  std::array<int, kNumManeuvers> maneuver_steps{};
  /** Supervised steps by trigger, indexed by Trigger. */
  std::array<int, 5> trigger_steps{};
  /** Supervised steps on which no maneuver kept a positive predicted clearance. */
  int fallbacks = 0;
  /** Smallest clearance seen after any step, metres. */
  double min_clearance_m = std::numeric_limits<double>::infinity();
  /** Adds another run's counts. */
  void Merge(const SupervisorStats& other);
};

/**
 * The world-frame velocity command of a controller's action in `frame` (ActionFrame::
 * ActionToVelocityCommand), or NaN on every axis when the action has a non-finite entry or not
 * 3 entries: what the supervisor's non-finite trigger reads.
 */
Eigen::Vector3d ProposedVelocity(const ActionFrame& frame, const EnvConfig& config,
                                 const Eigen::Ref<const policy::Action>& action);

/**
 * Wraps any controller's proposed command (DESIGN §6), deciding from a PerceivedState only (no
 * simulator: the env, the flight stack and the ROS node hand it what the UAV knows). Each
 * physics step, it takes over when
 *  - the current clearance is below trigger_ratio × safety_distance (1.6 m by default), or
 *  - flying the proposed action for one step would end below that, with obstacles moved by the
 *    prediction model, or
 *  - the proposed command is not finite (a NaN or Inf action);
 * and keeps control until the clearance exceeds the safety distance again (hysteresis).
 *
 * In control, it predicts each of the five maneuvers — left turn, right turn, dive, tilt
 * (straight retreat), climb — for horizon_s with the UAV kinematics at the emergency limits and
 * FCL clearances to the moving obstacles, and flies the one with the largest predicted minimum
 * clearance. Directions, with n the unit vector from the nearest obstacle's nearest surface
 * point to the UAV (away from the threat), h the horizontal heading (velocity, or the goal
 * direction when nearly still) and ℓ = ẑ × h (left):
 *   left = ℓ + b·n, right = −ℓ + b·n, dive = −ẑ + b·n, climb = ẑ + b·n, tilt = n,
 * each normalised and flown at the env's emergency_speed (b = retreat_blend) within its
 * emergency limits (FlightContext::emergency_limits: ±emergency_speed per axis, emergency_accel).
 * A maneuver whose predicted path would leave the bounds or go below the altitude floor (the
 * path is clamped to the volume, as the vehicle's is: it slides along the floor or the wall) is
 * only chosen when every maneuver would, or when no maneuver that stays inside keeps a positive
 * predicted clearance and it predicts a larger one: the volume is preferred, never at the
 * price of a collision the prediction sees (a UAV on the floor under a descending obstacle,
 * where every maneuver but climb points down).
 *
 * On the truth (PerceivedState::estimated false) the obstacles are the map's static ones and the
 * tracks, at their perceived centres and velocities; on an estimate, see the estimate view
 * (SupervisorView::kEstimate, safety_supervisor_estimate.cpp).
 *
 * Culling (the decisions are those of computing every clearance, set_exhaustive): an obstacle
 * is skipped wherever a lower bound shows that it cannot change the outcome — the state's
 * nearest obstacles bound every other one; World::ClearanceLowerBound at its centre less its
 * displacement over the step for the predicted trigger and for prediction_range; in the maneuver
 * predictions, a bound over the whole horizon (its current bound less the UAV's and the
 * obstacle's largest predicted displacements), then per predicted step, smallest bound first,
 * so that the minimum is found with few exact queries. A maneuver stops as soon as it falls to
 * the best one so far, and maneuvers leaving the flight volume are not predicted while another
 * stays inside and keeps a positive clearance.
 *
 * One instance per env (it holds the hysteresis state); not thread-safe.
 */
class SafetySupervisor {
 public:
  /** @throws geometry::ConfigError when config is invalid. */
  explicit SafetySupervisor(SupervisorConfig config);

  /** Clears the hysteresis state and the tracks' memory; call at the start of every flight. */
  void Reset();
  /**
   * Decides for the perceived state and the controller's proposed world-frame velocity
   * command (ProposedVelocity: NaN entries for a non-finite action).
   */
  SupervisorDecision Decide(const PerceivedState& state, const FlightContext& context,
                            const Eigen::Vector3d& proposed_velocity);
  /** Decide, counted in stats() (one physics step; the step's clearance: ObserveClearance). */
  SupervisorDecision Supervise(const PerceivedState& state, const FlightContext& context,
                               const Eigen::Vector3d& proposed_velocity);
  /** Counts a clearance the flight reached (stats().min_clearance_m), metres. */
  void ObserveClearance(double clearance_m);

  /**
   * How far from the UAV the truth view (a state that is not `estimated`) reads
   * PerceivedState::tracks, metres, for a UAV at `velocity` in `context` among moving
   * obstacles no faster than `obstacle_speed_bound_mps`: a decision on a state whose tracks
   * reach this far (PerceivedState::tracks_range_m) is the decision on every track, bit for
   * bit. The larger of prediction_range and the predicted trigger's reach (its threshold, one
   * step of the UAV and of the fastest obstacle); +inf with set_exhaustive(true).
   */
  double TrackRange(const Eigen::Vector3d& velocity, const FlightContext& context,
                    double obstacle_speed_bound_mps) const;

  /** The velocity command of a maneuver in the perceived state. */
  Eigen::Vector3d ManeuverCommand(const PerceivedState& state, const FlightContext& context,
                                  Maneuver maneuver) const;

  /** The validated configuration. */
  const SupervisorConfig& config() const { return config_; }
  /** Counts since construction or the last ResetStats(). */
  const SupervisorStats& stats() const { return stats_; }
  /** Zeroes stats(). */
  void ResetStats() { stats_ = SupervisorStats{}; }
  /** Whether the supervisor currently holds control. */
  bool active() const { return active_; }
  /**
   * For tests and benchmarks: with `on`, every prediction computes the clearance to every
   * obstacle it considers at every step (no culling, no early stop), as before culling. The
   * trigger, maneuver, command, chosen clearance and fallback are the same either way; only
   * SupervisorDecision::predicted_clearance of maneuvers that cannot win differs.
   */
  void set_exhaustive(bool on) { exhaustive_ = on; }
  /** Whether predictions compute every clearance (set_exhaustive). */
  bool exhaustive() const { return exhaustive_; }

 private:
  // A known obstacle of the truth view: the map's static ones and the tracks.
  struct Known {
    int obstacle = -1;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  };
  // Calls visit(Known) for every known obstacle of the state: the map's static obstacles in
  // active() order, then the tracks in their order (the env's active() order).
  template <typename Visit>
  static void ForEachKnown(const PerceivedState& state, Visit visit);
  // ForEachKnown's visits of every track and of the static obstacles i with
  // map.ClearanceLowerBound(i, p, centre) < range_m (found through the map's index), in the
  // same order: what a ForEachKnown visitor that skips static obstacles by that bound sees.
  template <typename Visit>
  static void ForEachKnownNear(const PerceivedState& state, const Eigen::Vector3d& p,
                               double range_m, Visit visit);

  // The UAV positions after 1..steps steps of the command at `limits` from `start`, into
  // path[0..steps); whether the unclamped path would leave the flight volume.
  bool PredictPath(const UavState& start, const FlightContext& context,
                   const Eigen::Vector3d& velocity_command, int steps,
                   const KinematicLimits& limits, Eigen::Vector3d* path) const;
  // Obstacle centre at time offset dt from now under the prediction model.
  Eigen::Vector3d PredictCenter(const PerceivedState& state, const Known& obstacle,
                                double dt) const;
  // The constant-velocity model: one function for every caller, so that every prediction of a
  // centre rounds alike.
  static Eigen::Vector3d Extrapolate(const Eigen::Vector3d& position,
                                     const Eigen::Vector3d& velocity, double dt);

  // The decision on the truth (PerceivedState::estimated false).
  SupervisorDecision DecideOnTruth(const PerceivedState& state, const FlightContext& context,
                                   const Eigen::Vector3d& proposed_velocity);
  // As ChooseManeuver, every clearance computed (set_exhaustive; the pre-culling code).
  int ChooseManeuverExhaustive(const PerceivedState& state, const FlightContext& context,
                               const std::array<Eigen::Vector3d, kNumManeuvers>& commands,
                               int steps, SupervisorDecision* decision);
  // The culled paths (supervisor_culling.cpp). Whether any known obstacle moved dt ahead
  // comes below `threshold` of `next`.
  bool PredictedBelow(const PerceivedState& state, const FlightContext& context,
                      const Eigen::Vector3d& next, double threshold) const;
  // nearby_: the known obstacles whose current clearance is below prediction_range.
  void FindNearby(const PerceivedState& state);
  // Predicts the maneuvers' commands for `steps` steps into the decision's
  // predicted_clearance; returns the index of the maneuver to fly.
  int ChooseManeuver(const PerceivedState& state, const FlightContext& context,
                     const std::array<Eigen::Vector3d, kNumManeuvers>& commands, int steps,
                     SupervisorDecision* decision);
  // The smallest clearance along maneuver m's predicted path (paths_), or, once it is known to
  // be at or below `to_beat`, the value reached.
  double PathClearance(const PerceivedState& state, int m, int steps, double to_beat);

  // The decision on the estimate (safety_supervisor_estimate.cpp): the view of DESIGN §12.
  SupervisorDecision DecideOnEstimate(const PerceivedState& state, const FlightContext& context,
                                      const Eigen::Vector3d& proposed_velocity);
  // The maneuver's command from the UAV at p with velocity v, the threat's nearest surface
  // point `threat` at clearance threat_distance (none: has_threat false) and the goal.
  Eigen::Vector3d ManeuverCommandFrom(const PerceivedState& state, const FlightContext& context,
                                      const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                                      bool has_threat, const Eigen::Vector3d& threat,
                                      double threat_distance, Maneuver maneuver) const;

  // An obstacle as the estimate view knows it: its centre now (latency compensated, coasting
  // while its track is lost), velocity and the margin its uncertainty asks for.
  struct Track {
    bool known = false;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    double seen_at_s = 0.0;  // state time of the estimate it comes from
  };
  struct Believed {
    int obstacle = -1;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    double margin_m = 0.0;
  };
  std::vector<Track> tracks_;        // per obstacle, this episode
  std::vector<Believed> believed_;   // scratch
  SupervisorConfig config_;
  SupervisorStats stats_;
  bool active_ = false;
  bool exhaustive_ = false;
  std::vector<Known> nearby_;  // obstacles considered in predictions (scratch)
  // Scratch of the culled predictions: per nearby obstacle, its lower bound now and its
  // largest predicted displacement; its predicted centres by step (row-major
  // [obstacle][step]); per maneuver the predicted UAV positions [maneuver][step] and the
  // largest displacement.
  std::vector<double> nearby_bounds_;
  std::vector<double> nearby_drifts_;
  std::vector<Eigen::Vector3d> predicted_centers_;
  std::vector<Eigen::Vector3d> paths_;
  std::array<double, kNumManeuvers> path_drifts_{};
  std::vector<double> scratch_bounds_;
};

}  // namespace uavnav::hybrid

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
#include "uavnav/hybrid/supervisor_config.h"
#include "uavnav/hybrid/uav_nav_env.h"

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
   * maneuver that would leave the flight volume while another would not is not predicted
   * (NaN). With SafetySupervisor::set_exhaustive, every entry is exact.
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
 * Wraps any controller's proposed action (DESIGN §6). Each step, it takes over when
 *  - the current clearance is below trigger_ratio × safety_distance (1.6 m by default), or
 *  - flying the proposed action for one step would end below that, with obstacles moved by the
 *    prediction model, or
 *  - the proposed action is not finite;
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
 * emergency limits (UavNavEnv::emergency_limits(): ±emergency_speed per axis, emergency_accel).
 * A maneuver whose predicted path would leave the bounds or go below the altitude floor is
 * only chosen when every maneuver would.
 *
 * Culling (the decisions are those of computing every clearance, set_exhaustive): an obstacle
 * is skipped wherever a lower bound shows that it cannot change the outcome —
 * geometry::World::SweepLowerBound (the sphere holding its whole motion, grown by its speed
 * bound for a constant-velocity prediction; no trajectory evaluated) for the predicted trigger
 * and for prediction_range, then World::ClearanceLowerBound at its centre; in the maneuver
 * predictions, a bound over the whole horizon (its current bound less the UAV's and the
 * obstacle's largest predicted displacements), then per predicted step, smallest bound first,
 * so that the minimum is found with few exact queries. A maneuver stops as soon as it falls to
 * the best one so far, and maneuvers leaving the flight volume are not predicted while another
 * stays inside.
 *
 * One instance per env (it holds the hysteresis state); not thread-safe.
 */
class SafetySupervisor {
 public:
  /** @throws geometry::ConfigError when config is invalid. */
  explicit SafetySupervisor(SupervisorConfig config);

  /** Clears the hysteresis state; call after every env.Reset. */
  void Reset();
  /** Decides for the env's current state and the controller's proposed action. */
  SupervisorDecision Decide(const UavNavEnv& env, const Eigen::Ref<const policy::Action>& proposed);
  /**
   * One env decision of the proposed action, with the supervisor deciding before every physics
   * substep (action_repeat of them): each substep flies either the proposed action or the chosen
   * maneuver (emergency limits). Records the decision as supervised in the env's episode info
   * when any substep was, and updates stats() per substep.
   * @param env the env to step.
   * @param proposed the controller's action for this decision.
   * @param decision the last substep decision that supervised, else the last one.
   */
  policy::StepResult Step(UavNavEnv& env, const Eigen::Ref<const policy::Action>& proposed,
                          SupervisorDecision* decision = nullptr);

  /** The velocity command of a maneuver in the env's current state. */
  Eigen::Vector3d ManeuverCommand(const UavNavEnv& env, Maneuver maneuver) const;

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
  // The UAV positions after 1..steps steps of the command at `limits`, into path[0..steps);
  // whether the unclamped path would leave the flight volume.
  bool PredictPath(const UavNavEnv& env, const Eigen::Vector3d& velocity_command, int steps,
                   const KinematicLimits& limits, Eigen::Vector3d* path) const;
  // The minimum clearance to the obstacles in nearby_ along path[0..steps), every one.
  double PredictClearance(const UavNavEnv& env, const Eigen::Vector3d* path, int steps) const;
  // Obstacle centre at time offset dt from now under the prediction model.
  Eigen::Vector3d PredictCenter(const UavNavEnv& env, int obstacle, double dt) const;
  // The constant-velocity model: one function for every caller, so that every prediction of a
  // centre rounds alike.
  static Eigen::Vector3d Extrapolate(const Eigen::Vector3d& position,
                                     const Eigen::Vector3d& velocity, double dt);

  // As ChooseManeuver, every clearance computed (set_exhaustive; the pre-culling code).
  int ChooseManeuverExhaustive(const UavNavEnv& env,
                               const std::array<Eigen::Vector3d, kNumManeuvers>& commands,
                               int steps, SupervisorDecision* decision);
  // The culled paths (supervisor_culling.cpp). Whether any active obstacle moved dt ahead
  // comes below `threshold` of `next`.
  bool PredictedBelow(const UavNavEnv& env, const Eigen::Vector3d& next, double threshold) const;
  // nearby_: the active obstacles whose current clearance is below prediction_range.
  void FindNearby(const UavNavEnv& env);
  // Predicts the maneuvers' commands for `steps` steps into the decision's
  // predicted_clearance; returns the index of the maneuver to fly.
  int ChooseManeuver(const UavNavEnv& env,
                     const std::array<Eigen::Vector3d, kNumManeuvers>& commands, int steps,
                     SupervisorDecision* decision);
  // The smallest clearance along maneuver m's predicted path (paths_), or, once it is known to
  // be at or below `to_beat`, the value reached.
  double PathClearance(const UavNavEnv& env, int m, int steps, double to_beat);

  // The decision on the estimate (safety_supervisor_estimate.cpp): the view of DESIGN §12.
  SupervisorDecision DecideOnEstimate(const UavNavEnv& env,
                                      const Eigen::Ref<const policy::Action>& proposed);
  // The maneuver's command from the UAV at p with velocity v, the threat's nearest surface
  // point `threat` at clearance threat_distance (none: has_threat false) and the goal.
  Eigen::Vector3d ManeuverCommandFrom(const UavNavEnv& env, const Eigen::Vector3d& p,
                                      const Eigen::Vector3d& v, bool has_threat,
                                      const Eigen::Vector3d& threat, double threat_distance,
                                      Maneuver maneuver) const;

  // An obstacle as the estimate view knows it: its centre now (latency compensated, coasting
  // while its track is lost), velocity and the margin its uncertainty asks for.
  struct Track {
    bool known = false;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    double seen_at_s = 0.0;  // env time of the estimate it comes from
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
  std::vector<int> nearby_;  // obstacles considered in predictions (scratch)
  // Scratch of the culled predictions: per nearby obstacle, its centre now, its lower bound
  // now and its largest predicted displacement; its predicted centres by step (row-major
  // [obstacle][step]); per maneuver the predicted UAV positions [maneuver][step] and the
  // largest displacement.
  std::vector<Eigen::Vector3d> nearby_centers_;
  std::vector<double> nearby_bounds_;
  std::vector<double> nearby_drifts_;
  std::vector<Eigen::Vector3d> predicted_centers_;
  std::vector<Eigen::Vector3d> paths_;
  std::array<double, kNumManeuvers> path_drifts_{};
  std::vector<double> scratch_bounds_;
};

}  // namespace uavnav::hybrid

#pragma once
/**
 * @file
 * The flight stack (DESIGN §13): what the UAV knows → a velocity command, through the
 * observation builder, a controller and the safety supervisor. The simulator, Python, the
 * benchmark and the ROS node all fly with it.
 */

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/observation_builder.h"
#include "uavnav/hybrid/perceived_state.h"
#include "uavnav/hybrid/safety_supervisor.h"
#include "uavnav/hybrid/supervisor_config.h"

namespace uavnav::hybrid {

/** A velocity command for the vehicle, and how it came about. */
struct FlightCommand {
  /** Velocity command, world frame, m/s. */
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  /** Its limits: the policy's, or the emergency ones while the supervisor flies. */
  KinematicLimits limits;
  /** The supervisor's decision (trigger kNone: the controller's command is flown). */
  SupervisorDecision decision;
};

/**
 * The command to fly for one physics step of a proposed world-frame velocity: the proposal at
 * the policy's limits, or, when `supervisor` (may be null) takes over, its maneuver at the
 * emergency limits (the decision counted in its stats).
 */
FlightCommand SupervisedCommand(SafetySupervisor* supervisor, const PerceivedState& state,
                                const FlightContext& context, const Eigen::Vector3d& proposed);

/**
 * One flight's decision pipeline on a PerceivedState, nothing of the simulator:
 *   ObservationBuilder (observation and its frame) → Controller (action) → the action's
 *   world-frame velocity (ProposedVelocity) → SafetySupervisor (optional; keeps or replaces it).
 *
 * A decision is Propose() once, then Supervise() before every physics step it is held for (the
 * supervisor re-decides at every step, DESIGN §6); Decide() is both for one step. Without a
 * controller, ProposeAction() takes an action from outside (an RL loop, Python).
 *
 * Not thread-safe (one per flight/thread).
 */
class FlightStack {
 public:
  /**
   * @param controller the decision maker (null: actions come from ProposeAction only).
   * @param supervisor the supervisor's settings (nullopt: no supervisor).
   * @throws geometry::ConfigError for an invalid supervisor config.
   */
  FlightStack(std::unique_ptr<Controller> controller, std::optional<SupervisorConfig> supervisor);

  /**
   * Starts a flight: the context, the map's static obstacles for the rays (state.map), the
   * frame, the controller (seeded) and the supervisor.
   * @throws as the controller's Reset (e.g. an agent whose observation size does not match).
   */
  void Reset(const FlightContext& context, const PerceivedState& state, uint64_t seed);

  /**
   * The controller's command for `state`: turns the frame toward the goal, writes the
   * observation, asks the controller. Returns the world-frame velocity (NaN for a non-finite
   * action). Precondition: a controller, Reset() called.
   */
  const Eigen::Vector3d& Propose(const PerceivedState& state);
  /** The same for an action decided outside (e.g. by Python), read in the observation's frame. */
  const Eigen::Vector3d& ProposeAction(const PerceivedState& state,
                                       const Eigen::Ref<const policy::Action>& action);

  /**
   * The command to fly for one physics step of the current proposal: the proposal at the
   * policy's limits, or the supervisor's maneuver at the emergency limits. Without a supervisor
   * a non-finite proposal is returned as it is (the caller refuses it).
   */
  FlightCommand Supervise(const PerceivedState& state);

  /** Propose(state), then Supervise(state): one decision of one physics step. */
  FlightCommand Decide(const PerceivedState& state);

  /** Counts a clearance the flight reached in the supervisor's stats (if any), metres. */
  void ObserveClearance(double clearance_m) {
    if (supervisor_) supervisor_->ObserveClearance(clearance_m);
  }

  /**
   * How far from the UAV Propose reads the state's tracks, metres (the controller's
   * Controller::track_range_m; 0 without a controller): the observation reads none.
   */
  double proposal_track_range_m() const {
    return controller_ ? controller_->track_range_m() : 0.0;
  }

  /** The last observation written by Propose/ProposeAction. */
  const policy::Observation& observation() const { return observation_; }
  /** The last action proposed. */
  const policy::Action& action() const { return action_; }
  /** The last proposal's velocity, world frame, m/s. */
  const Eigen::Vector3d& proposed_velocity() const { return proposed_; }
  /** The observation's frame. */
  const ActionFrame& frame() const { return builder_.frame(); }
  /** The flight's context (set by Reset). */
  const FlightContext& context() const { return context_; }
  /** The controller, or null. */
  Controller* controller() { return controller_.get(); }
  /** The supervisor, or null. */
  SafetySupervisor* supervisor() { return supervisor_ ? &*supervisor_ : nullptr; }
  /** The supervisor, or null. */
  const SafetySupervisor* supervisor() const { return supervisor_ ? &*supervisor_ : nullptr; }

 private:
  std::unique_ptr<Controller> controller_;
  std::optional<SafetySupervisor> supervisor_;
  FlightContext context_;
  ObservationBuilder builder_;
  policy::Observation observation_;
  policy::Action action_;
  Eigen::Vector3d proposed_ = Eigen::Vector3d::Zero();
};

}  // namespace uavnav::hybrid

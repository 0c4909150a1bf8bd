#pragma once
/**
 * @file
 * Flying a FlightStack in the simulator: UavNavEnv provides the perceived state and flies the
 * stack's commands. The evaluation, the benchmark, training demonstrations and Python's
 * supervised envs all step the env through these functions.
 */

#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/flight_stack.h"
#include "uavnav/hybrid/safety_supervisor.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {

/**
 * What `supervisor` decides on in `env`: env.perception() (what the UAV knows), or with
 * SupervisorView::kTruth the truth (env.true_perception(), an oracle for analysis); the truth's
 * tracks as far as SafetySupervisor::TrackRange.
 */
const PerceivedState& SupervisorState(const UavNavEnv& env, const SafetySupervisor& supervisor);

/** Starts the stack's flight on the env's episode (call after env.Reset(seed)). */
void ResetFlight(const UavNavEnv& env, FlightStack& stack, uint64_t seed);

/**
 * One env decision of the stack's controller: Propose on env.perception(), then the decision's
 * physics substeps (action_repeat), each flying FlightStack::Supervise's command. Records the
 * decision as supervised in the env's episode info when any substep was.
 * @param decision the last substep decision that supervised, else the last one (optional).
 * @throws std::invalid_argument for a non-finite action without a supervisor (as env.Step).
 */
policy::StepResult FlyDecision(UavNavEnv& env, FlightStack& stack,
                               SupervisorDecision* decision = nullptr);

/** FlyDecision with an action decided outside the stack (its controller is not asked). */
policy::StepResult FlyAction(UavNavEnv& env, FlightStack& stack,
                             const Eigen::Ref<const policy::Action>& action,
                             SupervisorDecision* decision = nullptr);

/**
 * One env decision of `proposed` with `supervisor` deciding before every physics substep: the
 * supervisor alone, without an observation or a controller (tests, tools). As FlyAction.
 */
policy::StepResult SupervisedStep(UavNavEnv& env, SafetySupervisor& supervisor,
                                  const Eigen::Ref<const policy::Action>& proposed,
                                  SupervisorDecision* decision = nullptr);

/** The supervisor's decision on the env's current state for a proposed action (tests, tools). */
SupervisorDecision DecideIn(const UavNavEnv& env, SafetySupervisor& supervisor,
                            const Eigen::Ref<const policy::Action>& proposed);

/**
 * A controller's input from the env's perception (its tracks as far as track_range_m) and an
 * observation of it.
 */
inline ControlInput InputOf(const UavNavEnv& env, const policy::Observation& observation,
                            double track_range_m = std::numeric_limits<double>::infinity()) {
  return ControlInput{env.perception(track_range_m), env.flight_context(), env.frame(),
                      observation};
}

/** controller.Reset on the env's episode (after env.Reset(seed)). */
inline void ResetIn(Controller& controller, const UavNavEnv& env, uint64_t seed) {
  controller.Reset(env.perception(), env.flight_context(), seed);
}

/** controller.Act on the env's perception and observation. */
inline policy::Action ActIn(Controller& controller, const UavNavEnv& env,
                            const policy::Observation& observation) {
  return controller.Act(InputOf(env, observation, controller.track_range_m()));
}

}  // namespace uavnav::hybrid

#include "uavnav/hybrid/simulated_flight.h"

#include <stdexcept>

namespace uavnav::hybrid {
namespace {

// One decision of a proposed world-frame velocity, `decide` supervising before every substep
// (null: none). The one stepping function of every supervised flight in the simulator.
template <typename Supervise>
policy::StepResult FlyProposal(UavNavEnv& env, const Eigen::Vector3d& proposed,
                               bool supervised_flight, Supervise supervise,
                               SupervisorDecision* decision_out) {
  if (!supervised_flight) {
    if (!proposed.allFinite()) {
      throw std::invalid_argument("UavNavEnv::Step: action has a non-finite entry");
    }
    return env.StepVelocityCommand(proposed, env.policy_limits());
  }
  int interventions = 0;
  bool supervised = false;
  SupervisorDecision reported;
  const UavNavEnv::SubstepHook hook = [&](const UavNavEnv& e, UavNavEnv::SubstepCommand* command) {
    const FlightCommand c = supervise(e);
    if (c.decision.supervising()) {
      command->velocity = c.velocity_mps;
      command->limits = c.limits;
      supervised = true;
      interventions += c.decision.intervention_started;
    }
    if (c.decision.supervising() || !reported.supervising()) reported = c.decision;
  };
  // A non-finite proposal triggers every substep: the hook replaces this placeholder command.
  const Eigen::Vector3d flown = proposed.allFinite() ? proposed : Eigen::Vector3d::Zero();
  policy::StepResult result = env.StepVelocityCommand(flown, env.policy_limits(), hook);
  if (supervised) env.RecordSupervisedStep(interventions);
  if (decision_out) *decision_out = reported;
  return result;
}

policy::StepResult FlyStack(UavNavEnv& env, FlightStack& stack, SupervisorDecision* decision) {
  const SafetySupervisor* supervisor = stack.supervisor();
  const auto supervise = [&](const UavNavEnv& e) {
    const FlightCommand c = stack.Supervise(SupervisorState(e, *supervisor));
    stack.ObserveClearance(e.min_clearance());
    return c;
  };
  policy::StepResult result =
      FlyProposal(env, stack.proposed_velocity(), supervisor != nullptr, supervise, decision);
  stack.ObserveClearance(env.min_clearance());
  return result;
}

}  // namespace

const PerceivedState& SupervisorState(const UavNavEnv& env, const SafetySupervisor& supervisor) {
  const double range = supervisor.TrackRange(env.ground_velocity(), env.flight_context(),
                                             env.world().max_speed_bound());
  return supervisor.config().view == SupervisorView::kTruth ? env.true_perception(range)
                                                            : env.perception(range);
}

void ResetFlight(const UavNavEnv& env, FlightStack& stack, uint64_t seed) {
  stack.Reset(env.flight_context(), env.perception(), seed);
}

policy::StepResult FlyDecision(UavNavEnv& env, FlightStack& stack, SupervisorDecision* decision) {
  stack.Propose(env.perception(stack.proposal_track_range_m()));
  return FlyStack(env, stack, decision);
}

policy::StepResult FlyAction(UavNavEnv& env, FlightStack& stack,
                             const Eigen::Ref<const policy::Action>& action,
                             SupervisorDecision* decision) {
  stack.ProposeAction(env.perception(0.0), action);  // the action is given: no track is read
  return FlyStack(env, stack, decision);
}

policy::StepResult SupervisedStep(UavNavEnv& env, SafetySupervisor& supervisor,
                                  const Eigen::Ref<const policy::Action>& proposed,
                                  SupervisorDecision* decision) {
  const Eigen::Vector3d velocity = ProposedVelocity(env.frame(), env.config(), proposed);
  const auto supervise = [&](const UavNavEnv& e) {
    const FlightCommand c = SupervisedCommand(&supervisor, SupervisorState(e, supervisor),
                                              e.flight_context(), velocity);
    supervisor.ObserveClearance(e.min_clearance());
    return c;
  };
  policy::StepResult result = FlyProposal(env, velocity, true, supervise, decision);
  supervisor.ObserveClearance(env.min_clearance());
  return result;
}

SupervisorDecision DecideIn(const UavNavEnv& env, SafetySupervisor& supervisor,
                            const Eigen::Ref<const policy::Action>& proposed) {
  return supervisor.Decide(SupervisorState(env, supervisor), env.flight_context(),
                           ProposedVelocity(env.frame(), env.config(), proposed));
}

}  // namespace uavnav::hybrid

#include "uavnav/hybrid/flight_stack.h"

#include <utility>

#include "uavnav/core/demand.h"

namespace uavnav::hybrid {

FlightStack::FlightStack(std::unique_ptr<Controller> controller,
                         std::optional<SupervisorConfig> supervisor)
    : controller_(std::move(controller)), builder_(EnvConfig{}), action_(3) {
  if (supervisor) supervisor_.emplace(*supervisor);
}

void FlightStack::Reset(const FlightContext& context, const PerceivedState& state, uint64_t seed) {
  UAVNAV_DEMAND(state.map != nullptr, "FlightStack::Reset: the perceived state has no map");
  context_ = context;
  builder_ = ObservationBuilder(context.config);
  builder_.Reset(*state.map, context_);
  builder_.UpdateFrame(state);
  observation_.resize(builder_.dim());
  if (controller_) controller_->Reset(state, context_, seed);
  if (supervisor_) supervisor_->Reset();
}

const Eigen::Vector3d& FlightStack::Propose(const PerceivedState& state) {
  UAVNAV_DEMAND(controller_ != nullptr, "FlightStack::Propose: no controller");
  builder_.UpdateFrame(state);
  builder_.Write(state, &observation_);
  action_ = controller_->Act(ControlInput{state, context_, builder_.frame(), observation_});
  proposed_ = ProposedVelocity(builder_.frame(), context_.config, action_);
  return proposed_;
}

const Eigen::Vector3d& FlightStack::ProposeAction(const PerceivedState& state,
                                                  const Eigen::Ref<const policy::Action>& action) {
  builder_.UpdateFrame(state);
  action_ = action;
  proposed_ = ProposedVelocity(builder_.frame(), context_.config, action_);
  return proposed_;
}

FlightCommand SupervisedCommand(SafetySupervisor* supervisor, const PerceivedState& state,
                                const FlightContext& context, const Eigen::Vector3d& proposed) {
  FlightCommand command;
  command.velocity_mps = proposed;
  command.limits = context.policy_limits;
  if (!supervisor) return command;
  command.decision = supervisor->Supervise(state, context, proposed);
  if (command.decision.supervising()) {
    command.velocity_mps = command.decision.velocity_command;
    command.limits = context.emergency_limits;
  }
  return command;
}

FlightCommand FlightStack::Supervise(const PerceivedState& state) {
  return SupervisedCommand(supervisor(), state, context_, proposed_);
}

FlightCommand FlightStack::Decide(const PerceivedState& state) {
  Propose(state);
  return Supervise(state);
}

}  // namespace uavnav::hybrid

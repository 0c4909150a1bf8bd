#include "uavnav/hybrid/uav_nav_env.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/planning/layout_path_check.h"

namespace uavnav::hybrid {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();


std::shared_ptr<const geometry::Scenario> RequireScenario(
    std::shared_ptr<const geometry::Scenario> scenario) {
  if (!scenario) throw geometry::ConfigError("UavNavEnv", "scenario", "must not be null");
  return scenario;
}

const EnvConfig& Validated(const EnvConfig& config) {
  config.Validate("UavNavEnv config");
  return config;
}

}  // namespace


UavNavEnv::UavNavEnv(std::shared_ptr<const geometry::Scenario> scenario, EnvConfig config)
    : scenario_(RequireScenario(std::move(scenario))),
      config_(Validated(config)),
      path_check_(planning::MakeLayoutPathCheck()),
      world_(scenario_, config_.uav_radius_m),
      builder_(config_) {
  SetFlightVolume(*scenario_);
  recent_positions_.assign(config_.hover_window, Eigen::Vector3d::Zero());
}

void UavNavEnv::SetFlightVolume(const geometry::Scenario& scenario) {
  context_ = FlightContext::For(config_, scenario);
  // The observation's origin is the file's bounds (a layout's own area only scales it).
  context_.observation_origin = scenario_->bounds_min();
}

policy::Observation UavNavEnv::CurrentObservation() const {
  policy::Observation observation(observation_dim());
  WriteObservation(&observation);
  return observation;
}

policy::Observation UavNavEnv::Reset(uint64_t seed) {
  if (scenario_->has_layout()) {
    // A new World only when the layout changes (consecutive seeds of a layout share it).
    const uint64_t index = geometry::LayoutIndex(*scenario_, seed);
    if (!layout_built_ || index != layout_index_) {
      world_ = geometry::World(geometry::SampleLayout(*scenario_, index, path_check_),
                               config_.uav_radius_m);
      layout_index_ = index;
      layout_built_ = true;
      // A layout may draw its own area (layout.area).
      SetFlightVolume(world_.scenario());
    }
    world_.SetEpisode(geometry::SampleEpisodeOn(world_.scenario_ptr(), seed, index));
  } else {
    world_.SetEpisode(geometry::SampleEpisode(*scenario_, seed));
  }
  world_.SetTime(0.0);
  ResetDisturbances(seed);
  builder_.Reset(world_, context_);
  physics_steps_ = 0;
  state_.position = scenario().start();
  state_.velocity.setZero();
  goal_distance_ = (goal() - state_.position).norm();
  max_steps_ = EpisodeMaxSteps(config_, state_.position, goal());
  last_terms_ = RewardTerms{};
  info_ = EpisodeInfo{};
  info_.seed = seed;
  info_.layout_index = layout_index_;
  for (int i = 0; i < 3; ++i) {
    info_.start[i] = scenario().start()[i];
    info_.goal[i] = goal()[i];
  }
  recent_next_ = 0;
  recent_count_ = 0;
  RememberPosition(state_.position);
  UpdateClearances();
  if (estimating_) PerceiveEstimate();
  builder_.UpdateFrame(observed_state());
  info_.min_clearance_m = min_clearance_;
  RecordFinalState();
  reset_done_ = true;
  policy::Observation observation(observation_dim());
  WriteObservation(&observation);
  return observation;
}

void UavNavEnv::CheckCanStep() const {
  if (!reset_done_) throw std::logic_error("UavNavEnv::Step: call Reset before the first step");
  if (info_.outcome != Outcome::kRunning) {
    throw std::logic_error("UavNavEnv::Step: the episode ended (" + ToString(info_.outcome) +
                           "), call Reset");
  }
}

policy::StepResult UavNavEnv::Step(const Eigen::Ref<const policy::Action>& action) {
  return Step(action, SubstepHook());
}

policy::StepResult UavNavEnv::Step(const Eigen::Ref<const policy::Action>& action,
                                   const SubstepHook& hook) {
  if (action.size() != 3) {
    throw std::invalid_argument("UavNavEnv::Step: action must have 3 entries, got " +
                                std::to_string(action.size()));
  }
  if (!action.allFinite()) {
    throw std::invalid_argument("UavNavEnv::Step: action has a non-finite entry");
  }
  CheckCanStep();
  const SubstepCommand command{ActionToVelocityCommand(Eigen::Vector3f(action)),
                               context_.policy_limits};
  return Advance(command, hook ? &hook : nullptr);
}

policy::StepResult UavNavEnv::StepVelocityCommand(const Eigen::Vector3d& velocity_command,
                                                  const KinematicLimits& limits) {
  return StepVelocityCommand(velocity_command, limits, SubstepHook());
}

policy::StepResult UavNavEnv::StepVelocityCommand(const Eigen::Vector3d& velocity_command,
                                                  const KinematicLimits& limits,
                                                  const SubstepHook& hook) {
  if (!velocity_command.allFinite()) {
    throw std::invalid_argument("UavNavEnv::StepVelocityCommand: non-finite velocity command");
  }
  if (!limits.valid()) {
    throw std::invalid_argument(
        "UavNavEnv::StepVelocityCommand: limits need max_horizontal_speed > 0, min_vertical_speed "
        "<= 0 < max_vertical_speed and max_accel > 0, all finite");
  }
  CheckCanStep();
  return Advance(SubstepCommand{velocity_command, limits}, hook ? &hook : nullptr);
}

void UavNavEnv::RecordSupervisedStep(int interventions_started) {
  ++info_.supervised_steps;
  info_.supervisor_interventions += interventions_started;
}

policy::StepResult UavNavEnv::Advance(const SubstepCommand& command, const SubstepHook* hook) {
  const double start_goal_distance = goal_distance_;
  // Eq. (9)'s approach bands.
  const auto bands = [](double x) {
    return 10.0 * std::max(0.0, 3.0 - x) + 20.0 * std::max(0.0, 2.0 - x);
  };
  const double rate_scale = 1.0 / config_.action_repeat;

  RewardTerms terms;
  bool collision = false;
  bool success = false;
  bool violated = false;
  for (int k = 0; k < config_.action_repeat && !collision && !success; ++k) {
    SubstepCommand substep = command;
    if (hook) {
      (*hook)(*this, &substep);
      if (!substep.velocity.allFinite() || !substep.limits.valid()) {
        throw std::invalid_argument(
            "UavNavEnv::Step: the substep hook left a non-finite command or invalid limits");
      }
    }
    const Eigen::Vector3d previous_position = state_.position;
    if (disturbed_) {
      state_ = PredictKinematics(state_, substep.velocity, substep.limits, context_.volume,
                                 config_.dt, Response());
      if (wind_on_) disturbance_.AdvanceWind(config_.dt);
    } else {
      state_ = PredictKinematics(state_, substep.velocity, substep.limits, context_.volume,
                                 config_.dt);
    }
    ++physics_steps_;
    // Time from the step count, not a running sum, so that it does not drift.
    world_.SetTime(physics_steps_ * config_.dt);
    UpdateClearances();
    if (estimating_) {
      history_[physics_steps_ % static_cast<int64_t>(history_.size())] = {state_.position,
                                                                          ground_velocity()};
      PerceiveEstimate();  // what the supervisor sees before the next substep
    }
    goal_distance_ = (goal() - state_.position).norm();
    info_.path_length_m += (state_.position - previous_position).norm();
    info_.min_clearance_m = std::min(info_.min_clearance_m, min_clearance_);

    const double d = goal_distance_;
    const double c = min_clearance_;
    if (config_.goal_reward == GoalReward::kPerStep) terms.goal += rate_scale * bands(d);
    // Eq. (10), with the profile's rule below the safety distance.
    if (c < config_.safety_distance_m) {
      violated = true;
      if (config_.profile == Profile::kPaper) {
        terms.obstacle += config_.safety_penalty;
        collision = true;
      } else if (c <= 0.0) {
        terms.obstacle += config_.contact_penalty;
        collision = true;
      } else {
        terms.obstacle += rate_scale * config_.safety_penalty;
      }
    } else if (c < config_.caution_distance_m) {
      terms.obstacle += rate_scale * (-2.0 / c);
    }
    success = !collision && d < config_.success_radius_m;
  }
  ++info_.steps;
  info_.time_s = physics_steps_ * config_.dt;
  if (violated) {
    info_.safety_violated = true;
    ++info_.safety_violation_steps;
  }

  terms.progress = start_goal_distance - goal_distance_;  // Eq. (8), summed over the substeps
  if (config_.goal_reward == GoalReward::kDifference) {
    terms.goal = bands(goal_distance_) - bands(start_goal_distance);
  }
  // Eq. (11): compare with the previous hover_window decisions, then remember this one.
  if (Hovering(state_.position)) terms.hover = config_.hover_penalty;
  RememberPosition(state_.position);
  if (success) terms.goal += config_.success_bonus;

  policy::StepResult result;
  result.reward = terms.Total();  // Eq. (12)
  last_terms_ = terms;
  if (collision) {
    info_.outcome = Outcome::kCollision;
    result.terminated = true;
  } else if (success) {
    info_.outcome = Outcome::kSuccess;
    result.terminated = true;
  } else if (info_.steps >= max_steps_) {
    info_.outcome = Outcome::kTimeout;
    result.truncated = true;
  }

  info_.episode_return += result.reward;
  RecordFinalState();
  if (estimating_) {
    // A new decision: tracks are lost and regained, and the observation is a fresh estimate.
    disturbance_.AdvanceTracks(moving_active_, static_cast<int>(scenario().obstacles().size()));
    PerceiveEstimate();
  }
  builder_.UpdateFrame(observed_state());

  if (observations_written_) {
    result.observation.resize(observation_dim());
    WriteObservation(&result.observation);
  }
  return result;
}

bool UavNavEnv::Hovering(const Eigen::Vector3d& p) const {
  // At step t the ring holds p_{t-W} .. p_{t-1} once t >= W (p_0 is pushed by Reset).
  if (recent_count_ < config_.hover_window) return false;
  const double limit_sq = config_.hover_displacement_m * config_.hover_displacement_m;
  // Slots [0, recent_count_) are this episode's (filled in order after Reset).
  for (int k = 0; k < recent_count_; ++k) {
    if ((p - recent_positions_[k]).squaredNorm() >= limit_sq) return false;
  }
  return true;
}

void UavNavEnv::RecordFinalState() {
  for (int i = 0; i < 3; ++i) info_.final_position[i] = state_.position(i);
  info_.final_goal_distance_m = goal_distance_;
}

void UavNavEnv::RememberPosition(const Eigen::Vector3d& p) {
  recent_positions_[recent_next_] = p;
  recent_next_ = (recent_next_ + 1) % config_.hover_window;
  recent_count_ = std::min(recent_count_ + 1, config_.hover_window);
}

void UavNavEnv::UpdateClearances() {
  // Culled unless a test or benchmark asks for every exact clearance: the lists are the same.
  world_.set_exhaustive(exhaustive_clearances_);
  if (!ReadsMovingObstacles()) {
    num_nearest_ = world_.NearestK(state_.position, kNearestObstacles, nearest_.data());
  } else {
    // One pass feeds both lists: all obstacles (reward, supervisor) and the moving ones (the
    // observation).
    world_.NearestK(state_.position, kNearestObstacles, nearest_.data(), &num_nearest_,
                    moving_.data(), &num_moving_);
  }
  min_clearance_ = num_nearest_ > 0 ? nearest_[0].distance_m : kInf;
  truth_stale_ = true;
  tracks_stale_ = true;
}

}  // namespace uavnav::hybrid

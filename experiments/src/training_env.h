#pragma once
// Internal: the env a training run flies (Train, its validation). Not installed.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uavnav/experiments/training.h"
#include "uavnav/hybrid/guided_env.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/policy/environment.h"

namespace uavnav::experiments::internal {

/**
 * One UavNavEnv per scenario of the run (TrainingConfig::scenarios, or its one `scenario`),
 * each seen through route guidance when the run is guided (hybrid::GuidedEnv). Reset(seed)
 * flies the component drawn by weight from the seed alone (no draw for one component, so a
 * plain run flies exactly what UavNavEnv would); ResetOn flies a chosen one (validation).
 */
class TrainingEnv : public policy::Environment {
 public:
  /** @throws geometry::ConfigError for a scenario file that does not load. */
  TrainingEnv(const TrainingConfig& config, const hybrid::EnvConfig& env_config);
  TrainingEnv(const TrainingEnv&) = delete;
  TrainingEnv& operator=(const TrainingEnv&) = delete;

  int observation_dim() const override { return envs_.front()->observation_dim(); }
  int action_dim() const override { return envs_.front()->action_dim(); }
  policy::Observation Reset(uint64_t seed) override;
  policy::StepResult Step(const Eigen::Ref<const policy::Action>& action) override;

  /** Episode `seed` of component `index`. */
  policy::Observation ResetOn(size_t index, uint64_t seed);
  /** The components (scenarios), in the config's order. */
  size_t size() const { return envs_.size(); }
  /** The component the current episode flies. */
  hybrid::UavNavEnv& env() { return *envs_[current_]; }
  const hybrid::UavNavEnv& env() const { return *envs_[current_]; }
  /** The scenario names joined by '+' (the checkpoint's train.scenario). */
  const std::string& name() const { return name_; }

 private:
  size_t Pick(uint64_t seed) const;

  std::vector<std::unique_ptr<hybrid::UavNavEnv>> envs_;
  std::vector<std::unique_ptr<hybrid::GuidedEnv>> guided_;  // empty unless guided
  std::vector<double> cumulative_;                          // normalised, ascending, last 1
  size_t current_ = 0;
  std::string name_;
};

/** The run's components as the config gives them: scenarios, or {scenario, 1, validation_episodes}.
 */
std::vector<TrainingScenario> TrainingScenarios(const TrainingConfig& config);

}  // namespace uavnav::experiments::internal

#include "training_env.h"

#include <algorithm>

#include "uavnav/geometry/scenario.h"
#include "uavnav/policy/random.h"

namespace uavnav::experiments::internal {

std::vector<TrainingScenario> TrainingScenarios(const TrainingConfig& config) {
  if (!config.scenarios.empty()) return config.scenarios;
  return {TrainingScenario{config.scenario, 1.0, config.validation_episodes}};
}

TrainingEnv::TrainingEnv(const TrainingConfig& config, const hybrid::EnvConfig& env_config) {
  const std::vector<TrainingScenario> scenarios = TrainingScenarios(config);
  double total = 0;
  for (const TrainingScenario& s : scenarios) total += s.weight;
  double sum = 0;
  for (const TrainingScenario& s : scenarios) {
    auto scenario =
        std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(s.scenario));
    name_ += (name_.empty() ? "" : "+") + scenario->name();
    envs_.push_back(std::make_unique<hybrid::UavNavEnv>(scenario, env_config));
    if (config.guided) {
      guided_.push_back(std::make_unique<hybrid::GuidedEnv>(
          envs_.back().get(), hybrid::GuidanceConfig::For(env_config)));
    }
    sum += s.weight;
    cumulative_.push_back(sum / total);
  }
  cumulative_.back() = 1.0;
}

size_t TrainingEnv::Pick(uint64_t seed) const {
  if (envs_.size() == 1) return 0;
  // A uniform draw in [0, 1) from the seed alone (53 bits of a mixed seed).
  const double u =
      static_cast<double>(policy::MixSeed(seed, 0x6d697874) >> 11) * (1.0 / 9007199254740992.0);
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
  return std::min(static_cast<size_t>(it - cumulative_.begin()), envs_.size() - 1);
}

policy::Observation TrainingEnv::ResetOn(size_t index, uint64_t seed) {
  current_ = index;
  return guided_.empty() ? envs_[index]->Reset(seed) : guided_[index]->Reset(seed);
}

policy::Observation TrainingEnv::Reset(uint64_t seed) { return ResetOn(Pick(seed), seed); }

policy::StepResult TrainingEnv::Step(const Eigen::Ref<const policy::Action>& action) {
  return guided_.empty() ? envs_[current_]->Step(action) : guided_[current_]->Step(action);
}

}  // namespace uavnav::experiments::internal

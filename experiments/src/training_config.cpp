// Loading and checking a training config (configs/train/*.yaml).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "uavnav/core/yaml_reader.h"
#include "uavnav/experiments/training.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/baseline_controllers.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using geometry::ConfigError;

// Reads one optional section with `fields`.
template <typename Config>
void ReadSection(const YAML::Node& root, const std::string& key, const std::string& source,
                 const core::YamlFields<Config>& fields, Config* config) {
  const YAML::Node node = root[key];
  if (node.IsDefined()) fields.Read(node, source, config, key);
}

}  // namespace

void TrainingConfig::Validate(const std::string& source) const {
  if (episodes < 1)
    throw ConfigError(source, "episodes", "must be >= 1, got " + std::to_string(episodes));
  if (validation_episodes < 0) {
    throw ConfigError(source, "validation_episodes",
                      "must be >= 0, got " + std::to_string(validation_episodes));
  }
  if (checkpoint_every < 1) {
    throw ConfigError(source, "checkpoint_every",
                      "must be >= 1, got " + std::to_string(checkpoint_every));
  }
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const std::string key = "scenarios[" + std::to_string(i) + "]";
    if (scenarios[i].scenario.empty()) throw ConfigError(source, key + ".scenario", "is required");
    if (!std::isfinite(scenarios[i].weight) || !(scenarios[i].weight > 0)) {
      throw ConfigError(source, key + ".weight",
                        "must be a finite number > 0, got " + std::to_string(scenarios[i].weight));
    }
    if (scenarios[i].validation_episodes < 0) {
      throw ConfigError(source, key + ".validation_episodes",
                        "must be >= 0, got " + std::to_string(scenarios[i].validation_episodes));
    }
  }
  if (!std::isfinite(validation_violation_weight) || validation_violation_weight < 0) {
    throw ConfigError(
        source, "validation_violation_weight",
        "must be a finite number >= 0, got " + std::to_string(validation_violation_weight));
  }
  if (!warmup_controller.empty())
    hybrid::RequireBaselineController(warmup_controller, source, "warmup_controller");
  try {
    agent.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(source, "agent", e.what());
  }
  try {
    trainer.Validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(source, "trainer", e.what());
  }
}

TrainingConfig LoadTrainingConfig(const std::string& path) {
  const YAML::Node root = core::LoadYamlMapFile(path);
  const std::set<std::string> sections = {"agent", "trainer", "exploration", "lr_schedule"};
  YAML::Node top;
  for (const auto& item : root) {
    const std::string key = core::YamlKey(item.first, path, "");
    if (!sections.count(key)) top[key] = item.second;
  }
  TrainingConfig config;
  core::YamlFields<TrainingConfig>()
      .String("name", &TrainingConfig::name)
      .String("scenario", &TrainingConfig::scenario)
      .String("env", &TrainingConfig::env)
      .String("warmup_controller", &TrainingConfig::warmup_controller)
      .String("init_checkpoint", &TrainingConfig::init_checkpoint)
      .Integer("episodes", &TrainingConfig::episodes)
      .Integer("checkpoint_every", &TrainingConfig::checkpoint_every)
      .Integer("validation_episodes", &TrainingConfig::validation_episodes)
      .Double("validation_violation_weight", &TrainingConfig::validation_violation_weight)
      .Bool("guided", &TrainingConfig::guided)
      .Custom("scenarios",
              [](const std::string& source, const std::string& key, const YAML::Node& node,
                 TrainingConfig* c) {
                if (!node.IsSequence() || node.size() == 0) {
                  throw ConfigError(source, key,
                                    "expected a non-empty list of {scenario, weight, "
                                    "validation_episodes}, got " +
                                        core::DescribeYaml(node));
                }
                const auto fields =
                    core::YamlFields<TrainingScenario>()
                        .String("scenario", &TrainingScenario::scenario)
                        .Double("weight", &TrainingScenario::weight)
                        .Integer("validation_episodes", &TrainingScenario::validation_episodes);
                for (size_t i = 0; i < node.size(); ++i) {
                  TrainingScenario entry;
                  fields.Read(node[i], source, &entry, key + "[" + std::to_string(i) + "]");
                  c->scenarios.push_back(entry);
                }
              })
      .Read(top, path, &config);
  if (config.name.empty()) config.name = fs::path(path).stem().string();
  const std::string base = fs::path(path).parent_path().string();
  config.scenario = core::ResolvePath(base, config.scenario);
  for (TrainingScenario& entry : config.scenarios)
    entry.scenario = core::ResolvePath(base, entry.scenario);
  config.env = core::ResolvePath(base, config.env);
  if (!config.init_checkpoint.empty())
    config.init_checkpoint = core::ResolvePath(base, config.init_checkpoint);

  using policy::AgentConfig;
  ReadSection(root, "agent", path,
              core::YamlFields<AgentConfig>()
                  .String("algorithm", &AgentConfig::algorithm)
                  .PositiveIntList("actor_hidden", &AgentConfig::actor_hidden)
                  .PositiveIntList("critic_hidden", &AgentConfig::critic_hidden)
                  .Double("actor_lr", &AgentConfig::actor_lr)
                  .Double("critic_lr", &AgentConfig::critic_lr)
                  .Double("alpha_lr", &AgentConfig::alpha_lr)
                  .Double("gamma", &AgentConfig::gamma)
                  .Double("tau", &AgentConfig::tau)
                  .Int("batch_size", &AgentConfig::batch_size)
                  .Double("initial_alpha", &AgentConfig::initial_alpha)
                  .Bool("auto_alpha", &AgentConfig::auto_alpha)
                  .Double("target_entropy_per_dim", &AgentConfig::target_entropy_per_dim)
                  .Double("log_std_min", &AgentConfig::log_std_min)
                  .Double("log_std_max", &AgentConfig::log_std_max)
                  .Int("policy_delay", &AgentConfig::policy_delay)
                  .Double("target_noise", &AgentConfig::target_noise)
                  .Double("target_noise_clip", &AgentConfig::target_noise_clip),
              &config.agent);
  using policy::TrainerConfig;
  ReadSection(root, "trainer", path,
              core::YamlFields<TrainerConfig>()
                  .Integer("seed", &TrainerConfig::seed)
                  .Int("replay_capacity", &TrainerConfig::replay_capacity)
                  .Integer("learning_starts", &TrainerConfig::learning_starts)
                  .Bool("keep_warmup", &TrainerConfig::keep_warmup)
                  .Int("update_threads", &TrainerConfig::update_threads)
                  .Int("updates_per_step", &TrainerConfig::updates_per_step),
              &config.trainer);
  using policy::ExplorationConfig;
  ReadSection(root, "exploration", path,
              core::YamlFields<ExplorationConfig>()
                  .Double("epsilon_initial", &ExplorationConfig::epsilon_initial)
                  .Double("epsilon_min", &ExplorationConfig::epsilon_min)
                  .Double("epsilon_decay", &ExplorationConfig::epsilon_decay)
                  .Double("noise_sigma0", &ExplorationConfig::noise_sigma0)
                  .Double("noise_sigma_min", &ExplorationConfig::noise_sigma_min)
                  .Double("noise_decay", &ExplorationConfig::noise_decay),
              &config.trainer.exploration);
  using policy::LrScheduleConfig;
  ReadSection(root, "lr_schedule", path,
              core::YamlFields<LrScheduleConfig>()
                  .String("type", &LrScheduleConfig::type)
                  .Double("decay", &LrScheduleConfig::decay)
                  .Double("floor", &LrScheduleConfig::floor)
                  .Double("linear_episodes", &LrScheduleConfig::linear_episodes),
              &config.trainer.lr_schedule);
  config.Validate(path);
  return config;
}

}  // namespace uavnav::experiments

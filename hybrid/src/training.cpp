// The training loop: Train() (config loading, the CSV log and the validation rollouts are in
// training_config.cpp, training_log.cpp and training_validation.cpp).
#include "uavnav/hybrid/training.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "training_internal.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/benchmark.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

namespace fs = std::filesystem;
using geometry::ConfigError;
using internal::Validation;

}  // namespace

TrainingOutputs TrainingOutputs::In(const std::string& out_dir) {
  const fs::path dir(out_dir);
  return {(dir / "train_log.csv").string(), (dir / "checkpoint.ckpt").string(),
          (dir / "model.ckpt").string(), (dir / "validation.csv").string(),
          (dir / "best_model.ckpt").string()};
}

policy::Metadata EnvMetadata(const EnvConfig& env, const std::string& scenario_name) {
  auto number = [](double x) {
    std::ostringstream out;
    out.precision(17);
    out << x;
    return out.str();
  };
  policy::Metadata metadata = {{"env.profile", ToString(env.profile)},
                               {"env.observation", ToString(env.observation)},
                               {"env.goal_reward", ToString(env.goal_reward)},
                               {"env.dt", number(env.dt)},
                               {"env.action_repeat", std::to_string(env.action_repeat)},
                               {"env.max_horizontal_speed", number(env.max_horizontal_speed_mps)},
                               {"env.min_vertical_speed", number(env.min_vertical_speed_mps)},
                               {"env.max_vertical_speed", number(env.max_vertical_speed_mps)},
                               {"env.max_steps", std::to_string(env.max_steps)},
                               {"env.uav_radius", number(env.uav_radius_m)},
                               {"env.safety_distance", number(env.safety_distance_m)},
                               {"train.scenario", scenario_name}};
  // The rays' scale is part of the policy's input; other observations do not use it (and their
  // checkpoints stay as they were).
  if (env.observation == ObservationType::kRays) metadata["env.ray_range"] = number(env.ray_range_m);
  return metadata;
}

EnvConfig ApplyEnvMetadata(EnvConfig env, const policy::Metadata& metadata) {
  if (auto it = metadata.find("env.profile"); it != metadata.end()) env.profile = ParseProfile(it->second);
  if (auto it = metadata.find("env.observation"); it != metadata.end()) {
    env.observation = ParseObservationType(it->second);
  }
  if (auto it = metadata.find("env.goal_reward"); it != metadata.end()) {
    env.goal_reward = ParseGoalReward(it->second);
  }
  // The decision interval is part of the policy: 0.5 s decisions flown at 0.1 s are another
  // controller. Checkpoints from before the key existed were trained with one substep.
  const auto number = [&](const char* key, double fallback) {
    const auto it = metadata.find(key);
    if (it == metadata.end()) return fallback;
    char* end = nullptr;
    const double value = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(value)) {
      throw ConfigError("checkpoint metadata", key, "not a number: '" + it->second + "'");
    }
    return value;
  };
  env.dt = number("env.dt", env.dt);
  const double repeat = number("env.action_repeat", 1.0);
  if (repeat != std::floor(repeat) || repeat < 1 || repeat > 1000) {
    throw ConfigError("checkpoint metadata", "env.action_repeat",
                      "must be an integer in [1, 1000], got " + std::to_string(repeat));
  }
  env.action_repeat = static_cast<int>(repeat);
  // The action mapping too (absent in checkpoints from before it was recorded: the env's).
  env.max_horizontal_speed_mps = number("env.max_horizontal_speed", env.max_horizontal_speed_mps);
  env.min_vertical_speed_mps = number("env.min_vertical_speed", env.min_vertical_speed_mps);
  env.max_vertical_speed_mps = number("env.max_vertical_speed", env.max_vertical_speed_mps);
  env.ray_range_m = number("env.ray_range", env.ray_range_m);
  if (!(env.ray_range_m > 0)) {
    throw ConfigError("checkpoint metadata", "env.ray_range",
                      "must be > 0, got " + metadata.at("env.ray_range"));
  }
  return env;
}

void Train(const TrainingConfig& config_in, const std::string& out_dir, int64_t seed_override,
           bool resume, const std::function<void(const TrainingProgress&)>& progress) {
  TrainingConfig config = config_in;
  if (seed_override >= 0) config.trainer.seed = static_cast<uint64_t>(seed_override);
  config.Validate();
  auto scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(config.scenario));
  const EnvConfig env_config = LoadEnvConfig(config.env);
  UavNavEnv env(scenario, env_config);
  const TrainingOutputs files = TrainingOutputs::In(out_dir);

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw ConfigError("command line", "--out", "cannot create '" + out_dir + "': " + ec.message());
  const bool has_run = fs::exists(files.checkpoint) || fs::exists(files.log_csv);
  if (has_run && !resume) {
    throw ConfigError("command line", "--out",
                      "'" + out_dir + "' already holds a training run; pass --resume to continue it "
                      "or choose another folder");
  }
  if (resume && !fs::exists(files.checkpoint)) {
    throw ConfigError("command line", "--resume", "no checkpoint in '" + out_dir + "' to resume from");
  }

  policy::Rng init_rng(policy::MixSeed(config.trainer.seed, 0x1417));
  std::unique_ptr<policy::Agent> agent =
      policy::MakeAgent(config.agent, env.observation_dim(), env.action_dim(), init_rng);
  policy::Trainer trainer(config.trainer, env.observation_dim(), env.action_dim());
  const policy::Metadata metadata = EnvMetadata(env_config, scenario->name());

  std::deque<double> recent_returns;
  std::deque<int> recent_success;
  if (resume) {
    trainer.LoadCheckpoint(files.checkpoint, agent.get());
    for (const std::string& row : internal::TruncateLog(files.log_csv, trainer.episode())) {
      std::stringstream fields(row);
      std::string episode, steps, ret, outcome;
      std::getline(fields, episode, ',');
      std::getline(fields, steps, ',');
      std::getline(fields, ret, ',');
      std::getline(fields, outcome, ',');
      recent_returns.push_back(std::stod(ret));
      recent_success.push_back(outcome == "success");
      if (recent_returns.size() > 50) recent_returns.pop_front(), recent_success.pop_front();
    }
  } else {
    WriteAtomically(files.log_csv, std::string(internal::kTrainingLogHeader) + "\n");
  }

  auto on_episode = [&](const policy::EpisodeStats& s) {
    const std::string outcome = ToString(env.episode_info().outcome);
    // The moving averages use the return as logged, so that a resumed run (which reads them
    // back from the log) computes the same figures.
    char logged_return[32];
    std::snprintf(logged_return, sizeof(logged_return), "%.6g", s.episode_return);
    recent_returns.push_back(std::stod(logged_return));
    recent_success.push_back(outcome == "success");
    if (recent_returns.size() > 50) recent_returns.pop_front(), recent_success.pop_front();
    TrainingProgress p;
    p.stats = s;
    p.outcome = outcome;
    for (double r : recent_returns) p.reward_ma50 += r / recent_returns.size();
    for (int x : recent_success) p.success_rate_50 += static_cast<double>(x) / recent_success.size();
    p.total_episodes = config.episodes;
    char row[512];
    std::snprintf(row, sizeof(row), "%lld,%lld,%s,%s,%.6g,%.4g,%.6g,%.6g,%.6g,%.3f\n",
                  static_cast<long long>(s.episode), static_cast<long long>(s.env_steps),
                  logged_return, outcome.c_str(), p.reward_ma50, p.success_rate_50, s.epsilon,
                  s.learning_rate, s.alpha, s.wall_seconds);
    internal::AppendToFile(files.log_csv, row);
    if (progress) progress(p);
    return true;
  };
  // Demonstrations during warmup: the controller flies, its actions go into the replay buffer.
  std::unique_ptr<Controller> demonstrator;
  policy::Trainer::WarmupPolicy warmup;
  if (!config.warmup_controller.empty()) {
    demonstrator = MakeBaselineController(config.warmup_controller, scenario, env_config);
    warmup = [&env, &demonstrator](const policy::Observation& obs, Eigen::Ref<policy::Action> action) {
      if (env.steps() == 0) demonstrator->Reset(env, env.episode_info().seed);
      action = demonstrator->Act(env, obs);
    };
  }
  // The best validation so far decides which policy best_model.ckpt holds.
  std::optional<Validation> best;
  auto record = [&best](const Validation& v) {
    const bool is_best = !best || v.BetterThan(*best);
    if (is_best) best = v;
    return is_best;
  };
  std::optional<UavNavEnv> validation_env;
  if (config.validation_episodes > 0) {
    validation_env.emplace(scenario, env_config);
    // On resume, the log keeps the rows up to the checkpoint (consistent with it).
    std::string csv = std::string(internal::kValidationHeader) + "\n";
    if (resume) {
      for (const Validation& v : internal::TruncateValidation(files.validation_csv, trainer.episode()))
        csv += internal::ValidationRow(v, record(v));
    }
    WriteAtomically(files.validation_csv, csv);
  }
  auto validate = [&] {
    if (!validation_env) return;
    const Validation v = internal::Validate(*validation_env, *agent, config.validation_episodes, trainer.episode());
    const bool is_best = record(v);
    // The best model first, then the row that names it: a crash in between leaves a log
    // that does not yet claim it.
    if (is_best) agent->Save(files.best_model, metadata);
    internal::AppendToFile(files.validation_csv, internal::ValidationRow(v, is_best));
  };
  // Train in chunks that end on checkpoint boundaries (Train always stops between episodes).
  while (trainer.episode() < config.episodes) {
    policy::TrainLimits limits;
    limits.max_episodes = std::min(config.episodes,
                                   (trainer.episode() / config.checkpoint_every + 1) * config.checkpoint_every);
    trainer.Train(env, *agent, limits, on_episode, warmup);
    validate();
    trainer.SaveCheckpoint(files.checkpoint, *agent, metadata);
  }
  agent->Save(files.final_model, metadata);
}

}  // namespace uavnav::hybrid

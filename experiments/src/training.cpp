// The training loop: Train() (config loading, the CSV log and the validation rollouts are in
// training_config.cpp, training_log.cpp and training_validation.cpp).
#include "uavnav/experiments/training.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "training_env.h"
#include "training_internal.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/core/build_info.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::experiments {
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

void Train(const TrainingConfig& config_in, const std::string& out_dir, int64_t seed_override,
           bool resume, const std::function<void(const TrainingProgress&)>& progress) {
  TrainingConfig config = config_in;
  if (seed_override >= 0) config.trainer.seed = static_cast<uint64_t>(seed_override);
  config.Validate();
  const hybrid::EnvConfig env_config = hybrid::LoadEnvConfig(config.env);
  internal::TrainingEnv env(config, env_config);
  const TrainingOutputs files = TrainingOutputs::In(out_dir);

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec)
    throw ConfigError("command line", "--out", "cannot create '" + out_dir + "': " + ec.message());
  const bool has_run = fs::exists(files.checkpoint) || fs::exists(files.log_csv);
  if (has_run && !resume) {
    throw ConfigError("command line", "--out",
                      "'" + out_dir +
                          "' already holds a training run; pass --resume to continue it "
                          "or choose another folder");
  }
  if (resume && !fs::exists(files.checkpoint)) {
    throw ConfigError("command line", "--resume",
                      "no checkpoint in '" + out_dir + "' to resume from");
  }

  policy::Rng init_rng(policy::MixSeed(config.trainer.seed, 0x1417));
  std::unique_ptr<policy::Agent> agent =
      policy::MakeAgent(config.agent, env.observation_dim(), env.action_dim(), init_rng);
  if (!resume && !config.init_checkpoint.empty()) agent->Load(config.init_checkpoint);
  policy::Trainer trainer(config.trainer, env.observation_dim(), env.action_dim());
  policy::Metadata metadata = hybrid::EnvMetadata(env_config, env.name());
  if (!config.name.empty()) metadata["train.name"] = config.name;
  if (config.guided) metadata["train.guided"] = "true";
  metadata["uavnav_version"] = core::VersionString();  // the build that trained it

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
    core::WriteFileAtomically(files.log_csv, std::string(internal::kTrainingLogHeader) + "\n");
  }

  auto on_episode = [&](const policy::EpisodeStats& s) {
    const std::string outcome = ToString(env.env().episode_info().outcome);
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
    for (int x : recent_success)
      p.success_rate_50 += static_cast<double>(x) / recent_success.size();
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
  std::unique_ptr<hybrid::Controller> demonstrator;
  policy::Trainer::WarmupPolicy warmup;
  if (!config.warmup_controller.empty()) {
    if (config.guided || env.size() > 1) {
      throw ConfigError(config.name, "warmup_controller",
                        "demonstrations fly one scenario, unguided (no scenarios, guided: false)");
    }
    demonstrator = hybrid::MakeBaselineController(config.warmup_controller,
                                                  env.env().scenario_ptr(), env_config);
    warmup = [&env, &demonstrator](const policy::Observation& obs,
                                   Eigen::Ref<policy::Action> action) {
      hybrid::UavNavEnv& e = env.env();
      if (e.steps() == 0) hybrid::ResetIn(*demonstrator, e, e.episode_info().seed);
      action = hybrid::ActIn(*demonstrator, e, obs);
    };
  }
  // The best validation so far decides which policy best_model.ckpt holds.
  std::optional<Validation> best;
  auto record = [&best, &config](const Validation& v) {
    const bool is_best = !best || v.BetterThan(*best, config.validation_violation_weight);
    if (is_best) best = v;
    return is_best;
  };
  std::vector<int64_t> validation_episodes;
  int64_t validation_total = 0;
  for (const TrainingScenario& s : internal::TrainingScenarios(config)) {
    validation_episodes.push_back(s.validation_episodes);
    validation_total += s.validation_episodes;
  }
  std::optional<internal::TrainingEnv> validation_env;
  if (validation_total > 0) {
    validation_env.emplace(config, env_config);
    // On resume, the log keeps the rows up to the checkpoint (consistent with it).
    std::string csv = std::string(internal::kValidationHeader) + "\n";
    if (resume) {
      for (const Validation& v :
           internal::TruncateValidation(files.validation_csv, trainer.episode()))
        csv += internal::ValidationRow(v, record(v));
    }
    core::WriteFileAtomically(files.validation_csv, csv);
  }
  auto validate = [&] {
    if (!validation_env) return;
    const Validation v =
        internal::Validate(*validation_env, *agent, validation_episodes, trainer.episode());
    const bool is_best = record(v);
    // The best model first, then the row that names it: a crash in between leaves a log
    // that does not yet claim it.
    if (is_best) agent->Save(files.best_model, metadata);
    internal::AppendToFile(files.validation_csv, internal::ValidationRow(v, is_best));
  };
  // Train in chunks that end on checkpoint boundaries (Train always stops between episodes).
  while (trainer.episode() < config.episodes) {
    policy::TrainLimits limits;
    limits.max_episodes =
        std::min(config.episodes,
                 (trainer.episode() / config.checkpoint_every + 1) * config.checkpoint_every);
    trainer.Train(env, *agent, limits, on_episode, warmup);
    validate();
    trainer.SaveCheckpoint(files.checkpoint, *agent, metadata);
  }
  agent->Save(files.final_model, metadata);
}

}  // namespace uavnav::experiments

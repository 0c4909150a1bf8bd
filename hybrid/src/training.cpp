#include "uavnav/hybrid/training.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/benchmark.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "yaml_fields.h"

namespace uavnav::hybrid {
namespace {

namespace fs = std::filesystem;
using geometry::ConfigError;

const char* kCsvHeader =
    "episode,env_steps,return,outcome,reward_ma50,success_rate_50,epsilon,lr,alpha,wall_seconds";

const char* kValidationHeader =
    "episode,success_rate,collision_rate,timeout_rate,mean_return,mean_final_goal_distance,best";

struct TopLevel {
  std::string scenario, env, warmup_controller;
  int64_t episodes = 0, checkpoint_every = 0, validation_episodes = 0;
};

// Deterministic validation of the current policy on `episodes` seeded episodes.
struct Validation {
  int64_t episode = 0;
  double success_rate = 0, collision_rate = 0, timeout_rate = 0, mean_return = 0;
  double mean_final_goal_distance = 0;
  // Most successes, then fewest collisions, then the highest return.
  bool BetterThan(const Validation& o) const {
    if (success_rate != o.success_rate) return success_rate > o.success_rate;
    if (collision_rate != o.collision_rate) return collision_rate < o.collision_rate;
    return mean_return > o.mean_return;
  }
};

Validation Validate(UavNavEnv& env, policy::Agent& agent, int64_t episodes, int64_t at_episode) {
  Validation v;
  v.episode = at_episode;
  policy::Rng unused(0);  // deterministic actions draw nothing
  policy::Action action(env.action_dim());
  for (int64_t i = 0; i < episodes; ++i) {
    policy::Observation obs = env.Reset(kValidationSeed + static_cast<uint64_t>(i));
    for (;;) {
      agent.ActInto(obs, true, unused, action);
      policy::StepResult r = env.Step(action);
      if (r.terminated || r.truncated) break;
      obs = std::move(r.observation);
    }
    const EpisodeInfo& info = env.episode_info();
    const double w = 1.0 / static_cast<double>(episodes);
    v.success_rate += w * (info.outcome == Outcome::kSuccess);
    v.collision_rate += w * (info.outcome == Outcome::kCollision);
    v.timeout_rate += w * (info.outcome == Outcome::kTimeout);
    v.mean_return += w * info.episode_return;
    v.mean_final_goal_distance += w * info.final_goal_distance_m;
  }
  return v;
}

// Rows of validation.csv up to `last_episode` (dropping later ones, as after a resume).
std::vector<Validation> TruncateValidation(const std::string& path, int64_t last_episode) {
  std::vector<Validation> kept;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    Validation v;
    long long episode = 0;
    if (std::sscanf(line.c_str(), "%lld,%lf,%lf,%lf,%lf,%lf", &episode, &v.success_rate,
                    &v.collision_rate, &v.timeout_rate, &v.mean_return,
                    &v.mean_final_goal_distance) != 6 ||
        episode > last_episode) {
      break;
    }
    v.episode = episode;
    kept.push_back(v);
  }
  return kept;
}

std::string ValidationRow(const Validation& v, bool best) {
  char row[256];
  std::snprintf(row, sizeof(row), "%lld,%.4f,%.4f,%.4f,%.6g,%.4f,%d\n",
                static_cast<long long>(v.episode), v.success_rate, v.collision_rate,
                v.timeout_rate, v.mean_return, v.mean_final_goal_distance, static_cast<int>(best));
  return row;
}

// Reads one optional section with `fields`.
template <typename Config>
void ReadSection(const YAML::Node& root, const std::string& key, const std::string& source,
                 const internal::YamlFields<Config>& fields, Config* config) {
  const YAML::Node node = root[key];
  if (node.IsDefined()) fields.Read(node, source, config, key);
}

// Keeps the first `rows` data rows of the log (dropping episodes after the checkpoint) and
// returns them.
std::vector<std::string> TruncateLog(const std::string& path, int64_t rows) {
  std::vector<std::string> kept;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (static_cast<int64_t>(kept.size()) < rows && std::getline(in, line)) kept.push_back(line);
  in.close();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << kCsvHeader << "\n";
    for (const auto& row : kept) out << row << "\n";
  }
  fs::rename(tmp, path);
  return kept;
}

}  // namespace

void TrainingConfig::Validate(const std::string& source) const {
  if (episodes < 1) throw ConfigError(source, "episodes", "must be >= 1, got " + std::to_string(episodes));
  if (validation_episodes < 0) {
    throw ConfigError(source, "validation_episodes",
                      "must be >= 0, got " + std::to_string(validation_episodes));
  }
  if (checkpoint_every < 1) {
    throw ConfigError(source, "checkpoint_every", "must be >= 1, got " + std::to_string(checkpoint_every));
  }
  if (!warmup_controller.empty()) {
    const auto names = BaselineControllerNames();
    if (std::find(names.begin(), names.end(), warmup_controller) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw ConfigError(source, "warmup_controller",
                        "unknown controller '" + warmup_controller + "' (expected " + list + ")");
    }
  }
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
  const YAML::Node root = internal::LoadYamlMapFile(path);
  const std::set<std::string> sections = {"agent", "trainer", "exploration", "lr_schedule"};
  YAML::Node top;
  for (const auto& item : root) {
    const std::string key = internal::KeyText(item.first, path, "");
    if (!sections.count(key)) top[key] = item.second;
  }
  TrainingConfig config;
  TopLevel t{config.scenario, config.env, config.warmup_controller, config.episodes,
             config.checkpoint_every, config.validation_episodes};
  internal::YamlFields<TopLevel>()
      .String("scenario", &TopLevel::scenario)
      .String("env", &TopLevel::env)
      .String("warmup_controller", &TopLevel::warmup_controller)
      .Integer("episodes", &TopLevel::episodes)
      .Integer("checkpoint_every", &TopLevel::checkpoint_every)
      .Integer("validation_episodes", &TopLevel::validation_episodes)
      .Read(top, path, &t);
  const std::string base = fs::path(path).parent_path().string();
  config.scenario = internal::ResolvePath(base, t.scenario);
  config.env = internal::ResolvePath(base, t.env);
  config.episodes = t.episodes;
  config.warmup_controller = t.warmup_controller;
  config.checkpoint_every = t.checkpoint_every;
  config.validation_episodes = t.validation_episodes;

  using policy::AgentConfig;
  ReadSection(root, "agent", path,
              internal::YamlFields<AgentConfig>()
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
              internal::YamlFields<TrainerConfig>()
                  .Integer("seed", &TrainerConfig::seed)
                  .Int("replay_capacity", &TrainerConfig::replay_capacity)
                  .Integer("learning_starts", &TrainerConfig::learning_starts)
                  .Bool("keep_warmup", &TrainerConfig::keep_warmup)
                  .Int("update_threads", &TrainerConfig::update_threads)
                  .Int("updates_per_step", &TrainerConfig::updates_per_step),
              &config.trainer);
  using policy::ExplorationConfig;
  ReadSection(root, "exploration", path,
              internal::YamlFields<ExplorationConfig>()
                  .Double("epsilon_initial", &ExplorationConfig::epsilon_initial)
                  .Double("epsilon_min", &ExplorationConfig::epsilon_min)
                  .Double("epsilon_decay", &ExplorationConfig::epsilon_decay)
                  .Double("noise_sigma0", &ExplorationConfig::noise_sigma0)
                  .Double("noise_sigma_min", &ExplorationConfig::noise_sigma_min)
                  .Double("noise_decay", &ExplorationConfig::noise_decay),
              &config.trainer.exploration);
  using policy::LrScheduleConfig;
  ReadSection(root, "lr_schedule", path,
              internal::YamlFields<LrScheduleConfig>()
                  .String("type", &LrScheduleConfig::type)
                  .Double("decay", &LrScheduleConfig::decay)
                  .Double("floor", &LrScheduleConfig::floor)
                  .Double("linear_episodes", &LrScheduleConfig::linear_episodes),
              &config.trainer.lr_schedule);
  config.Validate(path);
  return config;
}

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
                               {"env.max_horizontal_speed", number(env.max_horizontal_speed)},
                               {"env.min_vertical_speed", number(env.min_vertical_speed)},
                               {"env.max_vertical_speed", number(env.max_vertical_speed)},
                               {"env.max_steps", std::to_string(env.max_steps)},
                               {"env.uav_radius", number(env.uav_radius)},
                               {"env.safety_distance", number(env.safety_distance)},
                               {"train.scenario", scenario_name}};
  // The rays' scale is part of the policy's input; other observations do not use it (and their
  // checkpoints stay as they were).
  if (env.observation == ObservationType::kRays) metadata["env.ray_range"] = number(env.ray_range);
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
  env.max_horizontal_speed = number("env.max_horizontal_speed", env.max_horizontal_speed);
  env.min_vertical_speed = number("env.min_vertical_speed", env.min_vertical_speed);
  env.max_vertical_speed = number("env.max_vertical_speed", env.max_vertical_speed);
  env.ray_range = number("env.ray_range", env.ray_range);
  if (!(env.ray_range > 0)) {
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
    for (const std::string& row : TruncateLog(files.log_csv, trainer.episode())) {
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
    std::ofstream(files.log_csv, std::ios::trunc) << kCsvHeader << "\n";
  }
  std::ofstream log(files.log_csv, std::ios::app);
  if (!log) throw ConfigError(files.log_csv, "", "cannot write the training log");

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
    log << row << std::flush;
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
    std::string csv = std::string(kValidationHeader) + "\n";
    if (resume) {
      for (const Validation& v : TruncateValidation(files.validation_csv, trainer.episode()))
        csv += ValidationRow(v, record(v));
    }
    WriteAtomically(files.validation_csv, csv);
  }
  auto validate = [&] {
    if (!validation_env) return;
    const Validation v = Validate(*validation_env, *agent, config.validation_episodes, trainer.episode());
    const bool is_best = record(v);
    // The best model first, then the row that names it: a crash in between leaves a log
    // that does not yet claim it.
    if (is_best) agent->Save(files.best_model, metadata);
    std::ofstream(files.validation_csv, std::ios::app) << ValidationRow(v, is_best) << std::flush;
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

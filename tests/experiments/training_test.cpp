// Training on UavNavEnv: config files, the CSV log, checkpoints and bit-exact resume.
#include "uavnav/experiments/training.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "test_files.h"
#include "uavnav/core/build_info.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/policy_controller.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using testing::Lines;
using testing::TempDir;

// A small, fast run: tiny networks, short episodes.
std::string WriteSmallConfig(const std::string& dir, int episodes) {
  const std::string env = dir + "/env.yaml";
  std::ofstream(env) << "profile: hybrid\nobservation: extended27\nmax_steps: 60\n";
  const std::string path = dir + "/train.yaml";
  std::ofstream(path) << "scenario: " << UAVNAV_SOURCE_DIR
                      << "/configs/scenarios/paper_train.yaml\n"
                      << "env: env.yaml\nepisodes: " << episodes << "\ncheckpoint_every: 2\n"
                      << "agent: {algorithm: sac, actor_hidden: [16, 16], critic_hidden: [16, 16], "
                         "batch_size: 32}\n"
                      << "trainer: {seed: 5, replay_capacity: 1000, learning_starts: 50}\n"
                      << "exploration: {noise_sigma0: 0.3}\n"
                      << "lr_schedule: {type: exponential, decay: 0.99, floor: 0.5}\n";
  return path;
}

TEST_CASE("The shipped training configs load", "[training]") {
  const std::string dir = std::string(UAVNAV_SOURCE_DIR) + "/configs/train/";
  for (const char* name :
       {"paper_sac", "paper_td3", "paper_ddpg", "hybrid_sac", "hybrid_td3", "hybrid_ddpg"}) {
    INFO(name);
    const TrainingConfig c = LoadTrainingConfig(dir + name + ".yaml");
    // The paper's Table 2 in every config.
    CHECK(c.agent.actor_hidden == std::vector<int>{256, 256});
    CHECK(c.agent.critic_hidden == std::vector<int>{256, 256});
    CHECK(c.agent.batch_size == 128);
    CHECK(c.agent.gamma == 0.99);
    CHECK(c.agent.tau == 0.005);
    CHECK(c.trainer.replay_capacity == 100000);
    CHECK(fs::exists(c.scenario));  // resolved against the config's folder
    CHECK(fs::exists(c.env));
    CHECK(c.validation_episodes > 0);
  }
  for (const char* name : {"paper_sac", "paper_td3", "paper_ddpg"}) {
    INFO(name);
    const TrainingConfig c = LoadTrainingConfig(dir + name + ".yaml");
    // The paper's protocol: 2000 episodes, decaying epsilon-greedy, uniform random warmup.
    CHECK(c.episodes == 2000);
    CHECK(c.trainer.exploration.epsilon_initial == 0.5);
    CHECK(c.trainer.exploration.epsilon_min == 0.01);
    CHECK(c.trainer.exploration.epsilon_decay == 0.995);
    CHECK(c.warmup_controller.empty());
    CHECK(hybrid::LoadEnvConfig(c.env).goal_reward == hybrid::GoalReward::kPerStep);
  }
  for (const char* name : {"hybrid_sac", "hybrid_td3", "hybrid_ddpg"}) {
    INFO(name);
    const TrainingConfig c = LoadTrainingConfig(dir + name + ".yaml");
    // The hybrid recipe (README "Training"): demonstrations kept, no epsilon-greedy.
    CHECK(c.warmup_controller == "rrtstar_tracker");
    CHECK(c.trainer.keep_warmup);
    CHECK(c.trainer.exploration.epsilon_initial == 0.0);
    CHECK(c.trainer.exploration.epsilon_min == 0.0);
    const hybrid::EnvConfig env = hybrid::LoadEnvConfig(c.env);
    CHECK(env.goal_reward == hybrid::GoalReward::kDifference);
    CHECK(env.observation == hybrid::ObservationType::kExtended27);
  }
}

TEST_CASE("The experiment configs load", "[training]") {
  const TrainingConfig empty =
      LoadTrainingConfig(std::string(UAVNAV_SOURCE_DIR) + "/configs/train/hybrid_sac_empty.yaml");
  CHECK(empty.episodes == 100);
  CHECK(fs::exists(empty.scenario));
  // README "Training", change 1: the recipe with per-step bands and no kept demonstrations.
  const TrainingConfig per_step = LoadTrainingConfig(
      std::string(UAVNAV_SOURCE_DIR) + "/configs/train/experiments/hybrid_sac_per_step_bands.yaml");
  CHECK(per_step.episodes == 1200);
  CHECK(per_step.warmup_controller == "rrtstar_tracker");
  CHECK_FALSE(per_step.trainer.keep_warmup);
  const hybrid::EnvConfig env = hybrid::LoadEnvConfig(per_step.env);
  CHECK(env.goal_reward == hybrid::GoalReward::kPerStep);
  CHECK(env.observation == hybrid::ObservationType::kExtended27);
}

TEST_CASE("Bad training configs name the file, key and value", "[training][errors]") {
  const std::string dir = TempDir("bad_config");
  auto load = [&dir](const std::string& text) {
    std::ofstream(dir + "/t.yaml") << text;
    return LoadTrainingConfig(dir + "/t.yaml");
  };
  REQUIRE_THROWS_WITH(load("episodes: 0\n"),
                      Catch::Contains("t.yaml: episodes: must be >= 1, got 0"));
  REQUIRE_THROWS_WITH(load("epochs: 3\n"), Catch::Contains("t.yaml: epochs: unknown key"));
  REQUIRE_THROWS_WITH(load("agent: {gamma: high}\n"),
                      Catch::Contains("t.yaml: agent.gamma: expected a number, got 'high'"));
  REQUIRE_THROWS_WITH(load("agent: {actor_hidden: [256, -1]}\n"),
                      Catch::Contains("agent.actor_hidden: expected a list of positive integers"));
  REQUIRE_THROWS_WITH(load("agent: {algorithm: ppo}\n"), Catch::Contains("t.yaml: agent:"));
  REQUIRE_THROWS_WITH(load("exploration: {epsilon_decay: 1.5}\n"),
                      Catch::Contains("t.yaml: trainer:"));
  REQUIRE_THROWS_WITH(load("warmup_controller: pilot\n"),
                      Catch::Contains("t.yaml: warmup_controller: unknown controller 'pilot'"));
  REQUIRE_THROWS_WITH(
      load("trainer: {update_threads: 3}\n"),
      Catch::Contains("t.yaml: trainer: TrainerConfig.update_threads: must be 1 or 2, got 3"));
  REQUIRE_THROWS_WITH(load("validation_episodes: -1\n"),
                      Catch::Contains("t.yaml: validation_episodes: must be >= 0, got -1"));
  REQUIRE_THROWS_WITH(
      load("trainer: {keep_warmup: true, learning_starts: 100000}\n"),
      Catch::Contains("keep_warmup: learning_starts (100000) must be below replay_capacity"));
  REQUIRE_THROWS_WITH(load("trainer: {learning_starts: 1.5}\n"),
                      Catch::Contains("trainer.learning_starts: expected an integer"));
  REQUIRE_THROWS_WITH(load("scenarios: []\n"),
                      Catch::Contains("t.yaml: scenarios: expected a non-empty list"));
  REQUIRE_THROWS_WITH(load("scenarios: [{scenario: a.yaml, weight: 0}]\n"),
                      Catch::Contains("t.yaml: scenarios[0].weight: must be a finite number > 0"));
  REQUIRE_THROWS_WITH(load("scenarios: [{weight: 1}]\n"),
                      Catch::Contains("t.yaml: scenarios[0].scenario: is required"));
  REQUIRE_THROWS_WITH(load("scenarios: [{scenario: a.yaml, share: 1}]\n"),
                      Catch::Contains("t.yaml: scenarios[0].share: unknown key"));
  REQUIRE_THROWS_WITH(load("validation_violation_weight: -1\n"),
                      Catch::Contains("t.yaml: validation_violation_weight: must be a finite"));
}

TEST_CASE("Training writes the log, the checkpoints and a usable model", "[training]") {
  const std::string dir = TempDir("train_small");
  const TrainingConfig config = LoadTrainingConfig(WriteSmallConfig(dir, 4));
  Train(config, dir + "/out", -1, false);
  const TrainingOutputs files = TrainingOutputs::In(dir + "/out");
  const auto lines = Lines(files.log_csv);
  REQUIRE(lines.size() == 5);
  CHECK(
      lines[0] ==
      "episode,env_steps,return,outcome,reward_ma50,success_rate_50,epsilon,lr,alpha,wall_seconds");
  CHECK(lines[1].rfind("0,", 0) == 0);
  CHECK(lines[4].rfind("3,", 0) == 0);
  // The model flies in eval with the env settings it recorded.
  hybrid::PolicyController controller(files.final_model);
  CHECK(controller.metadata().at("env.observation") == "extended27");
  CHECK(controller.agent().observation_dim() == 27);
  // A second run into the same folder is refused rather than overwriting it.
  REQUIRE_THROWS_WITH(Train(config, dir + "/out", -1, false), Catch::Contains("--resume"));
}

TEST_CASE("Resuming equals training straight through, bit for bit", "[training]") {
  const std::string dir = TempDir("resume");
  const std::string config_path = WriteSmallConfig(dir, 6);
  const TrainingConfig full = LoadTrainingConfig(config_path);
  Train(full, dir + "/straight", -1, false);

  // Stop after 4 episodes (two checkpoints), then resume to 6 from the checkpoint.
  TrainingConfig first = full;
  first.episodes = 4;
  Train(first, dir + "/resumed", -1, false);
  // A crash after the checkpoint leaves extra log rows: resume must drop them.
  std::ofstream(TrainingOutputs::In(dir + "/resumed").log_csv, std::ios::app)
      << "99,0,0,timeout,0,0,0,0,0,0\n";
  Train(full, dir + "/resumed", -1, true);

  const auto a = TrainingOutputs::In(dir + "/straight"), b = TrainingOutputs::In(dir + "/resumed");
  hybrid::PolicyController one(a.final_model), two(b.final_model);
  CHECK(one.agent().update_steps() == two.agent().update_steps());
  CHECK(one.agent().StateChecksum() == two.agent().StateChecksum());
  const auto la = Lines(a.log_csv), lb = Lines(b.log_csv);
  REQUIRE(la.size() == lb.size());
  for (size_t i = 0; i < la.size(); ++i) {
    // Same episodes and returns; wall_seconds (the last column) differ.
    CHECK(la[i].substr(0, la[i].rfind(',')) == lb[i].substr(0, lb[i].rfind(',')));
  }
}

TEST_CASE("Two update threads: the same seed gives the same files, bit for bit",
          "[training][threads]") {
  const std::string dir = TempDir("threads");
  TrainingConfig config = LoadTrainingConfig(WriteSmallConfig(dir, 4));
  config.trainer.update_threads = 2;
  Train(config, dir + "/a", -1, false);
  Train(config, dir + "/b", -1, false);
  const auto a = TrainingOutputs::In(dir + "/a"), b = TrainingOutputs::In(dir + "/b");
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(bytes(a.final_model) == bytes(b.final_model));
  CHECK(!bytes(a.final_model).empty());
  const auto la = Lines(a.log_csv), lb = Lines(b.log_csv);
  REQUIRE(la.size() == 5);
  REQUIRE(la.size() == lb.size());
  for (size_t i = 0; i < la.size(); ++i)
    CHECK(la[i].substr(0, la[i].rfind(',')) == lb[i].substr(0, lb[i].rfind(',')));
}

TEST_CASE("Validation logs every checkpoint and keeps the best policy", "[training]") {
  const std::string dir = TempDir("validation");
  TrainingConfig config = LoadTrainingConfig(WriteSmallConfig(dir, 6));
  config.validation_episodes = 3;
  Train(config, dir + "/straight", -1, false);
  const TrainingOutputs files = TrainingOutputs::In(dir + "/straight");
  const auto rows = Lines(files.validation_csv);
  REQUIRE(rows.size() == 4);  // header + episodes 2, 4, 6
  CHECK(rows[0] ==
        "episode,success_rate,collision_rate,timeout_rate,mean_return,"
        "mean_final_goal_distance,safety_violation_rate,best");
  CHECK(rows[1].rfind("2,", 0) == 0);
  CHECK(rows[3].rfind("6,", 0) == 0);
  CHECK(rows[1].back() == '1');  // the first validation is the best so far by definition
  // Each row's rates are fractions of 3 episodes that sum to 1.
  for (size_t i = 1; i < rows.size(); ++i) {
    double success = 0, collision = 0, timeout = 0;
    REQUIRE(std::sscanf(rows[i].c_str(), "%*d,%lf,%lf,%lf", &success, &collision, &timeout) == 3);
    CHECK(success + collision + timeout == Approx(1.0).margin(1e-3));
    CHECK(std::fmod(3 * timeout + 1e-6, 1.0) < 1e-3);
  }
  hybrid::PolicyController best(files.best_model);
  CHECK(best.metadata().at("env.observation") == "extended27");

  // Validation leaves training untouched (it draws no training randomness)...
  TrainingConfig plain = config;
  plain.validation_episodes = 0;
  Train(plain, dir + "/plain", -1, false);
  CHECK(hybrid::PolicyController(TrainingOutputs::In(dir + "/plain").final_model)
            .agent()
            .StateChecksum() ==
        hybrid::PolicyController(files.final_model).agent().StateChecksum());
  CHECK_FALSE(fs::exists(TrainingOutputs::In(dir + "/plain").validation_csv));

  // ...and a resumed run rebuilds the same validation log.
  TrainingConfig first = config;
  first.episodes = 4;
  Train(first, dir + "/resumed", -1, false);
  std::ofstream(TrainingOutputs::In(dir + "/resumed").validation_csv, std::ios::app)
      << "6,1,0,0,999,0,1\n";  // a row after the checkpoint, as left by a crash
  Train(config, dir + "/resumed", -1, true);
  const auto resumed = Lines(TrainingOutputs::In(dir + "/resumed").validation_csv);
  REQUIRE(resumed.size() == rows.size());
  for (size_t i = 0; i < rows.size(); ++i) CHECK(resumed[i] == rows[i]);
}

TEST_CASE("A corrupt checkpoint is refused with a message naming the file", "[training][errors]") {
  const std::string dir = TempDir("corrupt");
  const std::string path = dir + "/model.ckpt";
  std::ofstream(path) << "not a checkpoint";
  REQUIRE_THROWS_WITH(hybrid::PolicyController(path), Catch::Contains(path));
}

TEST_CASE("rays: a trained checkpoint carries the observation and flies it", "[training][rays]") {
  const std::string dir = testing::TempDir("train_rays");
  std::ofstream(dir + "/env.yaml") << "observation: rays\nray_range: 12\nmax_steps: 40\n";
  std::ofstream(dir + "/train.yaml")
      << "scenario: " << UAVNAV_SOURCE_DIR << "/configs/scenarios/paper_train.yaml\n"
      << "env: env.yaml\nepisodes: 2\ncheckpoint_every: 1\n"
      << "agent: {algorithm: sac, actor_hidden: [16, 16], critic_hidden: [16, 16], "
         "batch_size: 16}\n"
      << "trainer: {seed: 3, replay_capacity: 500, learning_starts: 20}\n";
  Train(LoadTrainingConfig(dir + "/train.yaml"), dir + "/out", -1, false);
  hybrid::PolicyController controller(TrainingOutputs::In(dir + "/out").final_model);
  CHECK(controller.agent().observation_dim() == 61);
  const hybrid::EnvConfig env_config =
      hybrid::ApplyEnvMetadata(hybrid::EnvConfig{}, controller.metadata());
  CHECK(env_config.observation == hybrid::ObservationType::kRays);
  CHECK(env_config.ray_range_m == 12.0);
  // The recorded settings rebuild an env the agent can fly.
  auto scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(
      std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
  hybrid::UavNavEnv env(scenario, env_config);
  hybrid::ResetIn(controller, env, 11);
  policy::Observation o = env.Reset(11);
  REQUIRE(o.size() == controller.agent().observation_dim());
  for (int step = 0; step < 5 && env.running(); ++step) {
    const policy::Action a = hybrid::ActIn(controller, env, o);
    REQUIRE(a.allFinite());
    o = env.Step(a).observation;
  }
  CHECK(env.steps() == 5);
}

TEST_CASE("A navigator trains on the missions suite and flies a mission it is given",
          "[training][mission]") {
  const std::string dir = testing::TempDir("train_missions");
  std::ofstream(dir + "/env.yaml") << "observation: egocentric\naction_repeat: 5\nmax_steps: 30\n"
                                      "min_vertical_speed: -0.75\nmax_vertical_speed: 0.75\n";
  std::ofstream(dir + "/train.yaml")
      << "name: tiny_navigator_sac\nscenario: " << UAVNAV_SOURCE_DIR
      << "/configs/scenarios/missions_train.yaml\n"
      << "env: env.yaml\nepisodes: 2\ncheckpoint_every: 1\n"
      << "agent: {algorithm: sac, actor_hidden: [16, 16], critic_hidden: [16, 16], batch_size: "
         "16}\n"
      << "trainer: {seed: 4, replay_capacity: 500, learning_starts: 20}\n";
  Train(LoadTrainingConfig(dir + "/train.yaml"), dir + "/out", -1, false);
  hybrid::PolicyController controller(TrainingOutputs::In(dir + "/out").final_model);
  CHECK(controller.agent().observation_dim() == 59);
  CHECK(controller.metadata().at("train.name") == "tiny_navigator_sac");
  CHECK(controller.metadata().at("train.scenario") == "missions_train");
  CHECK(controller.metadata().at("uavnav_version") == core::VersionString());
  hybrid::EnvConfig env = hybrid::ApplyEnvMetadata(hybrid::EnvConfig{}, controller.metadata());
  CHECK(env.observation == hybrid::ObservationType::kEgocentric);
  CHECK(MethodName(env, controller, true) == "tiny_navigator/sac+supervisor");
  // A mission of its own on paper_test's obstacles: the env starts where it was told.
  const auto paper = std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR) +
                                   "/configs/scenarios/paper_test.yaml")
          .WithMission(Eigen::Vector3d(50, 10, 5), Eigen::Vector3d(10, 50, 10)));
  hybrid::UavNavEnv flight(paper, env);
  policy::Observation o = flight.Reset(1000000);
  CHECK(flight.position() == Eigen::Vector3d(50, 10, 5));
  hybrid::ResetIn(controller, flight, 1000000);
  for (int step = 0; step < 5 && flight.running(); ++step)
    o = flight.Step(hybrid::ActIn(controller, flight, o)).observation;
  CHECK(flight.steps() >= 1);
}

TEST_CASE("A guided run on a mixture starts from a checkpoint and validates every component",
          "[training][mission][guided]") {
  const std::string dir = testing::TempDir("train_mixture");
  std::ofstream(dir + "/env.yaml") << "observation: egocentric\naction_repeat: 5\nmax_steps: 20\n"
                                      "min_vertical_speed: -0.75\nmax_vertical_speed: 0.75\n";
  const std::string agent =
      "agent: {algorithm: sac, actor_hidden: [16, 16], critic_hidden: [16, 16], batch_size: 16}\n"
      "trainer: {seed: 4, replay_capacity: 500, learning_starts: 20}\n";
  std::ofstream(dir + "/base.yaml") << "name: base_sac\nscenario: " << UAVNAV_SOURCE_DIR
                                    << "/configs/scenarios/missions_train.yaml\n"
                                    << "env: env.yaml\nepisodes: 2\ncheckpoint_every: 2\n"
                                    << agent;
  Train(LoadTrainingConfig(dir + "/base.yaml"), dir + "/base", -1, false);
  const std::string scenarios = std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/";
  std::ofstream(dir + "/mix.yaml")
      << "name: mix_sac\nscenarios:\n"
      << "  - {scenario: " << scenarios << "traffic_train.yaml, weight: 1, validation_episodes: 2}\n"
      << "  - {scenario: " << scenarios << "missions_train.yaml, weight: 3, validation_episodes: 1}\n"
      << "guided: true\ninit_checkpoint: base/model.ckpt\nvalidation_violation_weight: 0.5\n"
      << "env: env.yaml\nepisodes: 4\ncheckpoint_every: 2\n"
      << agent;
  const TrainingConfig config = LoadTrainingConfig(dir + "/mix.yaml");
  REQUIRE(config.scenarios.size() == 2);
  CHECK(config.scenarios[1].weight == 3.0);
  CHECK(config.scenarios[0].validation_episodes == 2);
  CHECK(fs::exists(config.scenarios[0].scenario));  // resolved against the config's folder
  CHECK(config.init_checkpoint == dir + "/base/model.ckpt");
  CHECK(config.guided);
  Train(config, dir + "/mix", -1, false);
  const TrainingOutputs files = TrainingOutputs::In(dir + "/mix");
  hybrid::PolicyController controller(files.final_model);
  CHECK(controller.metadata().at("train.scenario") == "traffic_train+missions_train");
  CHECK(controller.metadata().at("train.guided") == "true");
  // Pooled over 2 + 1 validation episodes: every rate is a multiple of 1/3.
  const auto rows = Lines(files.validation_csv);
  REQUIRE(rows.size() == 3);
  CHECK(rows[0] ==
        "episode,success_rate,collision_rate,timeout_rate,mean_return,"
        "mean_final_goal_distance,safety_violation_rate,best");
  for (size_t i = 1; i < rows.size(); ++i) {
    double success = 0, collision = 0, timeout = 0, violation = 0;
    REQUIRE(std::sscanf(rows[i].c_str(), "%*d,%lf,%lf,%lf,%*f,%*f,%lf", &success, &collision,
                        &timeout, &violation) == 4);
    CHECK(success + collision + timeout == Approx(1.0).margin(1e-3));
    CHECK(std::fmod(3 * violation + 1e-3, 1.0) < 2e-3);
  }
  // The same config trains the same run (the mixture draws from the episode seeds alone).
  Train(config, dir + "/mix_again", -1, false);
  CHECK(Lines(TrainingOutputs::In(dir + "/mix_again").validation_csv) == rows);
}

}  // namespace
}  // namespace uavnav::experiments

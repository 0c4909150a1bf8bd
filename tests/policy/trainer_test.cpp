// Training loop: determinism, bit-exact resume, divergence handling, schedules.
#include "uavnav/policy/trainer.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "test_helpers.h"

namespace uavnav::policy {
namespace {

using testing::Pendulum;

AgentConfig Small(const std::string& algorithm) {
  return testing::SmallAgentConfig(algorithm, {32, 32}, {32, 32}, 32);
}

TrainerConfig Fast(uint64_t seed) {
  TrainerConfig t;
  t.seed = seed;
  t.replay_capacity = 5000;
  t.learning_starts = 300;
  return t;
}

struct Run {
  uint32_t agent_checksum;
  std::vector<double> returns;
};

Run TrainFor(const std::string& algorithm, uint64_t seed, int64_t steps) {
  Pendulum env;
  Rng init(seed);
  auto agent = MakeAgent(Small(algorithm), 3, 1, init);
  Trainer trainer(Fast(seed), 3, 1);
  Run run;
  trainer.Train(env, *agent, {steps}, [&](const EpisodeStats& s) {
    run.returns.push_back(s.episode_return);
    return true;
  });
  run.agent_checksum = agent->StateChecksum();
  return run;
}

TEST_CASE("Same seed gives bit-identical training after 1000 steps", "[trainer][determinism]") {
  for (const std::string algorithm : {"sac", "td3", "ddpg"}) {
    const Run a = TrainFor(algorithm, 17, 1000), b = TrainFor(algorithm, 17, 1000);
    const Run c = TrainFor(algorithm, 18, 1000);
    INFO(algorithm);
    CHECK(a.agent_checksum == b.agent_checksum);
    CHECK(a.returns == b.returns);
    CHECK(a.agent_checksum != c.agent_checksum);
  }
}

TEST_CASE("Train N, save, load, train M equals training N + M bit for bit",
          "[trainer][checkpoint]") {
  for (const std::string algorithm : {"sac", "td3", "ddpg"}) {
    INFO(algorithm);
    Pendulum env;
    // Uninterrupted run to 2000 steps.
    Rng init_a(5);
    auto straight = MakeAgent(Small(algorithm), 3, 1, init_a);
    Trainer trainer_a(Fast(5), 3, 1);
    trainer_a.Train(env, *straight, {2000});

    // 1000 steps, checkpoint, fresh objects (different initial weights), resume to 2000.
    const std::string path =
        std::string(UAVNAV_BINARY_DIR) + "/policy_test_resume_" + algorithm + ".ckpt";
    {
      Rng init_b(5);
      auto first = MakeAgent(Small(algorithm), 3, 1, init_b);
      Trainer trainer_b(Fast(5), 3, 1);
      trainer_b.Train(env, *first, {1000});
      trainer_b.SaveCheckpoint(path, *first, {{"note", "half way"}});
    }
    Rng init_c(999);
    auto resumed = MakeAgent(Small(algorithm), 3, 1, init_c);
    Trainer trainer_c(Fast(5), 3, 1);
    const Metadata m = trainer_c.LoadCheckpoint(path, resumed.get());
    CHECK(m.at("note") == "half way");
    CHECK(trainer_c.env_steps() == 1000);
    CHECK(trainer_c.episode() == 5);
    CHECK(ReadCheckpointInfo(path).has_trainer_state);
    trainer_c.Train(env, *resumed, {2000});

    CHECK(resumed->StateChecksum() == straight->StateChecksum());
    CHECK(resumed->update_steps() == straight->update_steps());
    CHECK(trainer_c.rng() == trainer_a.rng());
    CHECK(trainer_c.replay().total_added() == trainer_a.replay().total_added());
    CHECK(resumed->alpha() == straight->alpha());
    // The agent-only loader reads the same file.
    auto agent_only = LoadAgent(path);
    CHECK(agent_only->update_steps() == 1000 - 300 + 1);
    std::remove(path.c_str());
  }
}

// Pendulum whose reward turns NaN at a given step.
class PoisonedPendulum : public Pendulum {
 public:
  explicit PoisonedPendulum(int poison_step) : poison_step_(poison_step) {}
  StepResult Step(const Eigen::Ref<const Action>& action) override {
    StepResult r = Pendulum::Step(action);
    if (++count_ == poison_step_) r.reward = std::nan("");
    return r;
  }

 private:
  int poison_step_;
  int count_ = 0;
};

TEST_CASE("A NaN loss stops training with the update step named, parameters untouched",
          "[trainer]") {
  PoisonedPendulum env(450);
  Rng init(1);
  auto agent = MakeAgent(Small("sac"), 3, 1, init);
  TrainerConfig config = Fast(1);
  config.learning_starts = 400;
  Trainer trainer(config, 3, 1);
  const std::string path = std::string(UAVNAV_BINARY_DIR) + "/policy_test_nan.ckpt";
  uint32_t last_good = 0;
  bool threw = false;
  try {
    trainer.Train(env, *agent, {100000}, [&](const EpisodeStats&) {
      trainer.SaveCheckpoint(path, *agent);
      last_good = agent->StateChecksum();
      return true;
    });
  } catch (const DivergenceError& e) {
    threw = true;
    const std::string msg = e.what();
    INFO(msg);
    CHECK_THAT(msg, Catch::Contains("update step") && Catch::Contains("not finite") &&
                        Catch::Contains("episode") && Catch::Contains("env step"));
  }
  CHECK(threw);
  CHECK(agent->ParametersFinite());
  // The last checkpoint is intact and loads.
  auto reloaded = LoadAgent(path);
  CHECK(reloaded->StateChecksum() == last_good);
  std::remove(path.c_str());
}

TEST_CASE("A warmup policy replaces the random actions before learning starts", "[trainer]") {
  Pendulum env;
  Rng init(3);
  auto agent = MakeAgent(Small("sac"), 3, 1, init);
  TrainerConfig config = Fast(3);
  Trainer trainer(config, 3, 1);
  int calls = 0;
  // A demonstrator that pushes toward +0.25, and once out of range (clipped to 1).
  trainer.Train(env, *agent, TrainLimits{config.learning_starts + 100}, {},
                [&calls](const Observation&, Eigen::Ref<Action> a) { a(0) = ++calls == 7 ? 5.0f : 0.25f; });
  CHECK(calls == config.learning_starts);
  for (int i = 0; i < config.learning_starts; ++i) {
    CHECK(trainer.replay().action(i)(0) == (i == 6 ? 1.0f : 0.25f));
  }
  // After learning starts, the agent acts: not the demonstrator's constant.
  int differing = 0;
  for (int i = config.learning_starts; i < config.learning_starts + 100; ++i) {
    differing += trainer.replay().action(i)(0) != 0.25f;
  }
  CHECK(differing > 90);
}

// SAC's two-thread update is deterministic but sums differently (tests/policy/sac_threads_test);
// TD3 and DDPG update on one thread whatever the setting.
TEST_CASE("TD3 and DDPG train bit-identically with one or two update threads",
          "[trainer][determinism]") {
  for (const char* algorithm : {"td3", "ddpg"}) {
    INFO(algorithm);
    uint32_t checksum[2] = {0, 0};
    for (int threads : {1, 2}) {
      Pendulum env;
      Rng init(8);
      auto agent = MakeAgent(Small(algorithm), 3, 1, init);
      TrainerConfig config = Fast(8);
      config.update_threads = threads;
      Trainer trainer(config, 3, 1);
      trainer.Train(env, *agent, TrainLimits{1000});
      checksum[threads - 1] = agent->StateChecksum();
    }
    CHECK(checksum[0] == checksum[1]);
  }
  Rng init(1);
  auto agent = MakeAgent(Small("sac"), 3, 1, init);
  CHECK_THROWS_WITH(agent->SetUpdateThreads(3), Catch::Contains("must be 1 or 2, got 3"));
}

TEST_CASE("keep_warmup keeps the demonstrations in the buffer for good", "[trainer]") {
  Pendulum env;
  Rng init(4);
  auto agent = MakeAgent(Small("sac"), 3, 1, init);
  TrainerConfig config = Fast(4);
  config.replay_capacity = 1000;
  config.keep_warmup = true;
  Trainer trainer(config, 3, 1);
  // 2.5 buffer capacities of steps: without keep_warmup the demonstrations would be gone.
  trainer.Train(env, *agent, TrainLimits{2500}, {},
                [](const Observation&, Eigen::Ref<Action> a) { a(0) = 0.25f; });
  CHECK(trainer.replay().keep_first() == config.learning_starts);
  for (int i = 0; i < config.learning_starts; ++i) CHECK(trainer.replay().action(i)(0) == 0.25f);
  int agent_actions = 0;
  for (int i = config.learning_starts; i < config.replay_capacity; ++i) {
    agent_actions += trainer.replay().action(i)(0) != 0.25f;
  }
  CHECK(agent_actions > 650);
  TrainerConfig too_many = config;
  too_many.learning_starts = 1000;
  CHECK_THROWS_WITH(Trainer(too_many, 3, 1), Catch::Contains("keep_warmup: learning_starts (1000)"));
}

TEST_CASE("Exploration and LR schedules follow the paper's formulas", "[schedules]") {
  ExplorationSchedule exploration;
  CHECK(exploration.epsilon(0) == 0.5);
  CHECK(exploration.epsilon(100) == Approx(0.5 * std::pow(0.995, 100)));
  CHECK(exploration.epsilon(5000) == 0.01);
  CHECK(exploration.noise_sigma(10) == Approx(0.1 * std::pow(0.995, 10)));
  LrSchedule lr;
  CHECK(lr.Lambda(0) == 1.0);
  CHECK(lr.Lambda(100) == Approx(std::pow(0.999, 100)));
  CHECK(lr.Lambda(100000) == 0.1);
  LrScheduleConfig constant;
  constant.type = "constant";
  CHECK(LrSchedule(constant).Lambda(1234) == 1.0);
  LrScheduleConfig bad;
  bad.type = "cosine";
  CHECK_THROWS_WITH(LrSchedule(bad),
                    Catch::Contains("LrScheduleConfig.type") && Catch::Contains("cosine"));
  ExplorationConfig bad_eps;
  bad_eps.epsilon_initial = 1.5;
  CHECK_THROWS_WITH(ExplorationSchedule(bad_eps),
                    Catch::Contains("epsilon_initial") && Catch::Contains("1.5"));

  // ε-greedy frequency: with ε = 0.5 about half the actions are replaced.
  ExplorationConfig half;
  half.noise_sigma0 = 0.0;
  ExplorationSchedule s(half);
  Rng rng(8);
  int replaced = 0;
  for (int i = 0; i < 20000; ++i) {
    Action a = Action::Constant(1, 0.25f);
    s.Perturb(0, rng, a);
    replaced += a(0) != 0.25f;
  }
  CHECK(replaced == Approx(10000).margin(300));
}

TEST_CASE("Agent config validation names the field and value", "[agent]") {
  AgentConfig c;
  c.algorithm = "ppo";
  CHECK_THROWS_WITH(c.Validate(),
                    Catch::Contains("AgentConfig.algorithm") && Catch::Contains("ppo"));
  c = AgentConfig{};
  c.tau = 0;
  CHECK_THROWS_WITH(c.Validate(), Catch::Contains("AgentConfig.tau") && Catch::Contains("got 0"));
  c = AgentConfig{};
  c.critic_hidden = {};
  CHECK_THROWS_WITH(c.Validate(), Catch::Contains("critic_hidden"));
  Rng rng(1);
  CHECK_THROWS_WITH(MakeAgent(AgentConfig{}, 0, 3, rng), Catch::Contains("must be >= 1"));
  auto agent = MakeAgent(AgentConfig{}, 15, 3, rng);
  CHECK_THROWS_WITH(agent->Act(Observation::Zero(14), true, rng), Catch::Contains("size 15"));
  CHECK(agent->algorithm() == "sac");
  CHECK(agent->alpha() == Approx(0.2));
}

}  // namespace
}  // namespace uavnav::policy

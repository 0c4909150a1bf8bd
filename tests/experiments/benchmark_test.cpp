// The comparison benchmark: the shipped config, the output files and their schema (DESIGN §7).
#include "uavnav/experiments/benchmark.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_files.h"
#include "uavnav/experiments/training.h"
#include "uavnav/hybrid/policy_controller.h"
#include "uavnav/policy/agent.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using testing::Lines;
using testing::TempDir;

const std::string kSource = UAVNAV_SOURCE_DIR;

TEST_CASE("The shipped bench config has DESIGN's methods and matching checkpoints", "[bench]") {
  const BenchConfig config = LoadBenchConfig(kSource + "/configs/bench.yaml");
  CHECK(config.episodes == 2000);
  CHECK(config.seed == 1000000);
  std::set<std::string> names;
  for (const BenchMethod& m : config.methods) {
    INFO(m.name);
    names.insert(m.name);
    CHECK(fs::exists(m.env));
    if (m.checkpoint.empty() || !fs::exists(m.checkpoint)) continue;
    // A shipped checkpoint was trained with the profile its row's family stands for, and the
    // env file its row names agrees with what the checkpoint records (the decision interval
    // and the action mapping are part of the policy).
    const hybrid::PolicyController policy(m.checkpoint);
    const std::string family = m.name.substr(0, m.name.find('/'));
    const std::map<std::string, std::string> profile_of = {{"paper", "paper"},
                                                           {"paper_literal", "paper"},
                                                           {"hybrid", "hybrid"},
                                                           {"general", "hybrid"}};
    REQUIRE(profile_of.count(family) == 1);
    CHECK(policy.metadata().at("env.profile") == profile_of.at(family));
    CHECK(m.name.find(policy.agent().algorithm()) != std::string::npos);
    const hybrid::EnvConfig file = hybrid::LoadEnvConfig(m.env);
    const hybrid::EnvConfig applied = hybrid::ApplyEnvMetadata(file, policy.metadata());
    CHECK(applied.dt == file.dt);
    CHECK(applied.action_repeat == file.action_repeat);
    CHECK(applied.min_vertical_speed_mps == file.min_vertical_speed_mps);
    CHECK(applied.max_vertical_speed_mps == file.max_vertical_speed_mps);
    CHECK(applied.goal_reward == file.goal_reward);
    CHECK(applied.observation == file.observation);
  }
  for (const char* required :
       {"paper/sac", "paper/td3", "paper/ddpg", "hybrid/sac", "hybrid/sac+supervisor",
        "hybrid/td3+supervisor", "hybrid/rrtstar_tracker", "hybrid/potential_field",
        "hybrid/potential_field+supervisor", "hybrid/straight"}) {
    CHECK(names.count(required) == 1);
  }
}

TEST_CASE("RunBenchmark writes summary.json, summary.md and episodes.csv", "[bench]") {
  const std::string dir = TempDir("bench_small");
  std::ofstream(dir + "/bench.yaml")
      << "scenario: " << kSource << "/configs/scenarios/paper_test.yaml\n"
      << "episodes: 3\nseed: 77\nsupervisor: " << kSource << "/configs/supervisor.yaml\n"
      << "methods:\n"
      << "  - {name: hybrid/straight, controller: straight, env: " << kSource
      << "/configs/env/hybrid.yaml}\n"
      << "  - {name: hybrid/straight+supervisor, controller: straight, env: " << kSource
      << "/configs/env/hybrid.yaml, supervisor: true}\n"
      << "  - {name: hybrid/ghost, checkpoint: missing.ckpt, env: " << kSource
      << "/configs/env/hybrid.yaml}\n";
  const BenchResult result = RunBenchmark(LoadBenchConfig(dir + "/bench.yaml"), dir + "/out", 2);
  const auto& s = result.summary;
  CHECK(s["episodes"] == 3);
  CHECK(s["seed"] == 77);
  CHECK(s["reference_path_length"].get<double>() > 56.79);  // longer than the straight line
  REQUIRE(s["methods"].size() == 2);
  for (const auto& [name, m] : s["methods"].items()) {
    INFO(name);
    CHECK(m["episodes"] == 3);
    const double sum = m["success_rate"].get<double>() + m["collision_rate"].get<double>() +
                       m["timeout_rate"].get<double>();
    CHECK(sum == Approx(1.0));
  }
  // Flying blind into the obstacles collides; the supervisor prevents it.
  CHECK(s["methods"]["hybrid/straight"]["collision_rate"] == 1.0);
  CHECK(s["methods"]["hybrid/straight+supervisor"]["collision_rate"] == 0.0);
  CHECK(s["skipped"].contains("hybrid/ghost"));
  CHECK(s["skipped"]["hybrid/ghost"].get<std::string>().find("missing.ckpt") != std::string::npos);

  std::ifstream json_file(dir + "/out/summary.json");
  CHECK(nlohmann::json::parse(json_file)["methods"].size() == 2);
  const std::string table(
      (std::istreambuf_iterator<char>(std::ifstream(dir + "/out/summary.md").rdbuf())),
      std::istreambuf_iterator<char>());
  CHECK(table == result.table);
  CHECK(table.find("| hybrid/straight+supervisor | ") != std::string::npos);
  CHECK(table.find("| hybrid/ghost | skipped") != std::string::npos);

  // One row per method and episode, the same seeds for every method.
  const auto rows = Lines(dir + "/out/episodes.csv");
  REQUIRE(rows.size() == 1 + 2 * 3);
  CHECK(rows[0].rfind("method,episode_seed,outcome,", 0) == 0);
  for (int i = 0; i < 3; ++i) {
    const std::string seed = "," + std::to_string(77 + i) + ",";
    CHECK(rows[1 + i].find("hybrid/straight" + seed) == 0);
    CHECK(rows[4 + i].find("hybrid/straight+supervisor" + seed) == 0);
  }
  for (const char* leftover : {"summary.json.tmp", "summary.md.tmp", "episodes.csv.tmp"}) {
    CHECK_FALSE(fs::exists(dir + "/out/" + leftover));
  }
}

TEST_CASE("Bad bench configs name the file, key and value", "[bench][errors]") {
  const std::string dir = TempDir("bench_bad");
  auto load = [&dir](const std::string& text) {
    std::ofstream(dir + "/b.yaml") << "scenario: s.yaml\n" << text;
    return LoadBenchConfig(dir + "/b.yaml");
  };
  REQUIRE_THROWS_WITH(load("methods: []\n"),
                      Catch::Contains("b.yaml: methods: expected a non-empty list"));
  // Found by fuzzing: without the key, yaml-cpp's "invalid node" escaped, unkeyed (exit 1).
  REQUIRE_THROWS_WITH(load("episodes: 20\n"),
                      Catch::EndsWith("b.yaml: methods: missing (the list of methods to run)"));
  REQUIRE_THROWS_WITH(load("episodes: 20\nepisodes: 30\nmethods: []\n"),
                      Catch::EndsWith("b.yaml: duplicate key 'episodes' at line 3"));
  REQUIRE_THROWS_WITH(load("episodes: 0\nmethods: [{name: a, controller: straight, env: e}]\n"),
                      Catch::Contains("b.yaml: episodes: must be >= 1, got 0"));
  REQUIRE_THROWS_WITH(
      load("methods: [{name: a, controller: straight, checkpoint: c, env: e}]\n"),
      Catch::Contains("b.yaml: methods[0]: needs exactly one of controller and checkpoint"));
  REQUIRE_THROWS_WITH(load("methods: [{name: a, controller: straight}]\n"),
                      Catch::Contains("b.yaml: methods[0].env: missing"));
  REQUIRE_THROWS_WITH(load("methods: [{name: a, controller: straight, env: e},"
                           " {name: a, controller: random, env: e}]\n"),
                      Catch::Contains("b.yaml: methods[1].name: duplicate name 'a'"));
  REQUIRE_THROWS_WITH(load("methods: [{name: a, controller: straight, env: e, speed: 3}]\n"),
                      Catch::Contains("b.yaml: methods[0].speed: unknown key"));
  // A bad method anywhere in the list is reported with its key before anything runs.
  REQUIRE_THROWS_WITH(load("methods: [{name: a, controller: straight, env: e},"
                           " {name: b, controller: warp_drive, env: e}]\n"),
                      dir +
                          "/b.yaml: methods[1].controller: unknown controller 'warp_drive' "
                          "(expected straight, random, potential_field, rrtstar_tracker)");
  // One integer rule for every YAML file: 2.0 is the integer 2, 2.5 is not an integer.
  CHECK(load("episodes: 2.0\nmethods: [{name: a, controller: straight, env: e}]\n").episodes == 2);
  REQUIRE_THROWS_WITH(load("episodes: 2.5\nmethods: [{name: a, controller: straight, env: e}]\n"),
                      dir + "/b.yaml: episodes: expected an integer, got '2.5'");
}

TEST_CASE("A bench that fails leaves no output folder; a worker's exception reaches the caller",
          "[bench][errors][threads]") {
  const std::string dir = TempDir("bench_fails");
  // A policy for 5 observations, saved without env settings: the bench's env gives 27, which
  // the controller finds out in Reset, on an evaluation worker thread.
  policy::AgentConfig agent_config;
  agent_config.actor_hidden = {4};
  agent_config.critic_hidden = {4};
  policy::Rng rng(1);
  policy::MakeAgent(agent_config, 5, 3, rng)->Save(dir + "/five.ckpt");
  std::ofstream(dir + "/bench.yaml")
      << "scenario: " << kSource << "/configs/scenarios/paper_test.yaml\nepisodes: 4\n"
      << "methods:\n"
      << "  - {name: hybrid/straight, controller: straight, env: " << kSource
      << "/configs/env/hybrid_extended27.yaml}\n"
      << "  - {name: learned/five, checkpoint: five.ckpt, env: " << kSource
      << "/configs/env/hybrid_extended27.yaml}\n";
  const BenchConfig config = LoadBenchConfig(dir + "/bench.yaml");
  for (int threads : {1, 2}) {
    INFO(threads << " threads");
    CHECK_THROWS_WITH(RunBenchmark(config, dir + "/out", threads),
                      dir +
                          "/five.ckpt: the agent expects 5 observations, the environment gives 27 "
                          "(check the env config's observation type)");
    CHECK_FALSE(fs::exists(dir + "/out"));
  }
  // An output folder that existed before stays (only what the bench created is removed).
  fs::create_directories(dir + "/kept");
  CHECK_THROWS(RunBenchmark(config, dir + "/kept", 2));
  CHECK(fs::is_directory(dir + "/kept"));
}

}  // namespace
}  // namespace uavnav::experiments

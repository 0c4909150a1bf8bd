// The uavnav executable as a user runs it: JSON answers, exit codes and one-line errors.
#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include "apps/cli_runner.h"
#include <nlohmann/json.hpp>

#include "uavnav/geometry/world.h"

namespace {

using uavnav::testing::Cli;
using uavnav::testing::Run;

const std::string kTest = std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml";

TEST_CASE("clearance --json matches the library and lists obstacles in file order", "[cli]") {
  const Run run = Cli("clearance --scenario " + kTest + " --time 3.5 --point 30,30,7.5 --radius 0.3 --json");
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  auto scenario = std::make_shared<const uavnav::geometry::Scenario>(
      uavnav::geometry::Scenario::LoadFile(kTest));
  uavnav::geometry::World world(scenario, 0.3);
  world.SetTime(3.5);
  const Eigen::Vector3d p(30, 30, 7.5);
  REQUIRE(j["obstacles"].size() == scenario->obstacles().size());
  CHECK(j["time"] == 3.5);
  CHECK(j["point"] == nlohmann::json::array({30.0, 30.0, 7.5}));
  CHECK(j["min_clearance"].get<double>() == Approx(world.MinClearance(p)).margin(1e-12));
  for (size_t i = 0; i < scenario->obstacles().size(); ++i) {
    const auto& o = j["obstacles"][i];
    CHECK(o["name"] == scenario->obstacles()[i].name);
    const auto c = world.ClearanceTo(static_cast<int>(i), p);
    CHECK(o["clearance"].get<double>() == Approx(c.distance_m).margin(1e-12));
    CHECK(o["nearest_point"][0].get<double>() == Approx(c.nearest_point.x()).margin(1e-12));
  }
}

TEST_CASE("clearance with --seed lists only the episode's obstacles", "[cli]") {
  const Run run = Cli("clearance --scenario " + kTest + " --time 0 --point 10,10,5 --seed 4 --json");
  REQUIRE(run.exit_code == 0);
  CHECK(nlohmann::json::parse(run.out)["obstacles"].size() == 12);  // 5 static + 7 of 8
}

TEST_CASE("scene --json summarises the scenario", "[cli]") {
  const Run run = Cli("scene --scenario " + kTest + " --json");
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["name"] == "paper_test");
  CHECK(j["static_count"] == 5);
  CHECK(j["dynamic_count"] == 8);
  CHECK(j["active_dynamic_per_episode"] == 7);
}

TEST_CASE("Bad input exits 2 with one line naming the problem", "[cli]") {
  struct Case {
    std::string args, message;
  };
  const std::string bad_yaml = std::string(UAVNAV_BINARY_DIR) + "/cli_test_bad.yaml";
  {
    FILE* f = std::fopen(bad_yaml.c_str(), "w");
    std::fputs("start: [10, 10, 5]\ngoal: [50, 50, 10]\nstatic_obstacles:\n"
               "  - {name: a, shape: sphere, radius: -1, position: [30, 30, 10]}\n", f);
    std::fclose(f);
  }
  const std::vector<Case> cases = {
      {"scene --scenario /nonexistent.yaml", "/nonexistent.yaml: cannot read file"},
      {"scene --scenario " + bad_yaml, "cli_test_bad.yaml: static_obstacles[0].radius: must be > 0, got -1"},
      {"clearance --scenario " + kTest + " --time 0 --point 1,2", "--point: expected x,y,z"},
      {"clearance --scenario " + kTest + " --time 0 --point 1,2,3 --radius -1", "uav_radius"},
      {"clearance --scenario " + kTest + " --time abc --point 1,2,3", "--time"},
      {"scene --scenario configs/scenarios/generated_test.yaml --seed -1",
       "command line: --seed: must be >= 0, got -1"},
      {"teleport", "teleport"},
      {"train --config configs/train/navigator_sac.yaml --out /nonexistent/run --threads 3",
       "command line: --threads: must be 1 or 2, got 3"},
      {"eval --controller teleport --episodes 1", "unknown controller 'teleport'"},
      {"eval --controller straight --start 20,22 --episodes 1", "--start: expected x,y,z"},
      {"eval --controller straight --goal 70,22,15 --episodes 1 --no-reference",
       "command line: --goal: outside the bounds [[0, 0, 0], [60, 60, 30]], got [70, 22, 15]"},
      {"eval --controller straight --episodes 0 --no-reference", "episodes: must be >= 1"},
      {"eval --controller straight --supervisor maybe", "--supervisor: expected on or off"},
      {"eval --controller straight --episodes-csv /nonexistent/e.csv",
       "--episodes-csv: no folder '/nonexistent' to write into"},
      {"eval --checkpoint /nonexistent.ckpt --episodes 1", "/nonexistent.ckpt"},
      // Met on a worker thread: the same one line as with --threads 1, not an abort (exit 134).
      {"eval --checkpoint models/paper_literal_sac.ckpt --env configs/env/hybrid_extended27.yaml "
       "--threads 2 --episodes 4 --no-reference",
       "the agent expects 15 observations, the environment gives 27"},
      {"eval --checkpoint models/paper_literal_sac.ckpt --env configs/env/hybrid_extended27.yaml "
       "--threads 1 --episodes 4 --no-reference",
       "the agent expects 15 observations, the environment gives 27"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const Run run = Cli(c.args);
    CHECK(run.exit_code == 2);
    CHECK(run.out.empty());
    CHECK(run.err.find(c.message) != std::string::npos);
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);
  }
}

TEST_CASE("Every subcommand has --help", "[cli]") {
  for (const std::string cmd : {"scene", "clearance", "eval"}) {
    const Run run = Cli(cmd + " --help");
    CHECK(run.exit_code == 0);
    CHECK(run.out.find("--scenario") != std::string::npos);
  }
}

TEST_CASE("eval --json gives the DESIGN §7 fields", "[cli]") {
  const Run run = Cli("eval --controller straight --episodes 4 --threads 2 --json --quiet");
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  const auto& m = j["metrics"];
  for (const char* key : {"episodes", "success_rate", "collision_rate", "safety_violation_rate",
                          "timeout_rate", "mean_return", "mean_path_length", "path_length_ratio",
                          "mean_time_to_goal", "min_clearance", "interventions_per_episode",
                          "supervised_step_fraction", "ms_per_step"}) {
    CHECK(m.contains(key));
  }
  CHECK(m["episodes"] == 4);
  CHECK(m["success_rate"].get<double>() + m["collision_rate"].get<double>() +
            m["timeout_rate"].get<double>() == Approx(1.0));
}

}  // namespace

namespace {

TEST_CASE("Long commands report progress in plain lines when stderr is a log file", "[cli]") {
  // stderr is a file here: ten lines, no carriage returns, the last one "done"; --quiet: none.
  const Run run = Cli("eval --controller straight --episodes 20 --no-reference --json");
  REQUIRE(run.exit_code == 0);
  CHECK(run.err.find('\r') == std::string::npos);
  CHECK(run.err.find("eval: straight episodes 2/20  ") == 0);
  CHECK(run.err.find(" left\n") != std::string::npos);
  CHECK(run.err.size() >= std::string("eval: straight episodes 20/20  0 s, done\n").size());
  CHECK(run.err.substr(run.err.size() - std::string(", done\n").size()) == ", done\n");
  size_t lines = 0;
  for (char c : run.err) lines += c == '\n';
  CHECK(lines == 10);
  CHECK(Cli("eval --controller straight --episodes 20 --no-reference --json --quiet").err.empty());
}

}  // namespace

// Bench methods with a mission of their own (`start:` / `goal:`): read and checked as
// `uavnav eval --start/--goal` checks them, flown from their start to their goal, measured
// against their own reference, fingerprinted and recorded with their own scene.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "test_files.h"
#include "uavnav/core/config_error.h"
#include "uavnav/experiments/bench_shard.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/experiments/reference_path.h"

namespace uavnav::experiments {
namespace {

using testing::TempDir;
const std::string kSource = UAVNAV_SOURCE_DIR;
const std::string kEnv = kSource + "/configs/env/hybrid.yaml";

// A bench file of paper_test's first `episodes` test episodes with these method lines.
std::string WriteBench(const std::string& dir, int episodes, const std::string& methods) {
  std::ofstream(dir + "/bench.yaml")
      << "scenario: " << kSource << "/configs/scenarios/paper_test.yaml\nepisodes: " << episodes
      << "\nseed: 1000000\nmethods:\n"
      << methods;
  return dir + "/bench.yaml";
}

TEST_CASE("A bench method's start and goal are read and checked as eval's --start/--goal",
          "[bench][errors]") {
  const std::string dir = TempDir("bench_mission_keys");
  const std::string method = "  - {name: a, controller: straight, env: " + kEnv + "}\n";
  const auto load = [&](const std::string& keys) {
    return LoadBenchConfig(WriteBench(
        dir, 2, method + "  - {name: b, controller: straight, env: " + kEnv + ", " + keys + "}\n"));
  };
  const BenchConfig config = load("goal: [50, 50, 12]");
  CHECK_FALSE(config.methods[0].start);
  CHECK_FALSE(config.methods[0].goal);
  CHECK_FALSE(config.methods[1].start);
  REQUIRE(config.methods[1].goal);
  CHECK(*config.methods[1].goal == Eigen::Vector3d(50, 50, 12));
  CHECK(*load("start: [50, 10, 5], goal: [10, 50, 10]").methods[1].start ==
        Eigen::Vector3d(50, 10, 5));

  const std::string file = dir + "/bench.yaml: ";
  REQUIRE_THROWS_WITH(load("start: [1, 2]"),
                      file + "methods[1].start: expected a list of 3 numbers, got a list of 2");
  REQUIRE_THROWS_WITH(load("goal: here"),
                      Catch::StartsWith(file + "methods[1].goal: expected a list of 3 numbers"));
  REQUIRE_THROWS_WITH(load("goal: [50, 50, .nan]"),
                      Catch::StartsWith(file + "methods[1].goal[2]: "));
  // The mission's own checks, word for word those of `uavnav eval --start/--goal`.
  const auto paper = geometry::Scenario::LoadFile(kSource + "/configs/scenarios/paper_test.yaml");
  const auto eval_error = [&](const std::optional<Eigen::Vector3d>& start,
                              const std::optional<Eigen::Vector3d>& goal) {
    try {
      paper.WithMission(start, goal);
    } catch (const core::ConfigError& e) {
      return e.detail();
    }
    return std::string("no error");
  };
  REQUIRE_THROWS_WITH(load("goal: [50, 50, 0.2]"),
                      file + "methods[1].goal: below min_altitude (0.5 m), got [50, 50, 0.2]");
  CHECK(eval_error(std::nullopt, Eigen::Vector3d(50, 50, 0.2)) ==
        "below min_altitude (0.5 m), got [50, 50, 0.2]");
  REQUIRE_THROWS_WITH(load("start: [70, 10, 5]"),
                      file + "methods[1].start: " + eval_error(Eigen::Vector3d(70, 10, 5), {}));
  CHECK_THAT(eval_error(Eigen::Vector3d(70, 10, 5), {}), Catch::StartsWith("outside the bounds"));
  // Inside an obstacle (paper_test's pillar_a stands at x, y = 21, 22).
  const std::string detail = eval_error(Eigen::Vector3d(20, 22, 15), {});
  CHECK(detail == "within 4 m of obstacle 'pillar_a' (0 m), got [20, 22, 15]");
  REQUIRE_THROWS_WITH(load("start: [20, 22, 15]"), file + "methods[1].start: " + detail);
}

TEST_CASE("A method's own mission is flown and measured against its own reference",
          "[bench][planning]") {
  const std::string dir = TempDir("bench_mission_run");
  const BenchConfig config = LoadBenchConfig(WriteBench(
      dir, 2,
      "  - {name: file, controller: rrtstar_tracker, env: " + kEnv + "}\n" +
          "  - {name: own, controller: rrtstar_tracker, env: " + kEnv + ", goal: [50, 50, 12]}\n"));
  const BenchShard whole = RunBenchShard(config, ShardSpec{}, 2);
  REQUIRE(whole.runs.size() == 2);
  // The reference of the mission flown, planned here independently of the bench.
  const auto paper =
      std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(config.scenario));
  const auto own = std::make_shared<const geometry::Scenario>(
      paper->WithMission(std::nullopt, Eigen::Vector3d(50, 50, 12)));
  const double own_reference = PlanReferencePath(own, hybrid::LoadEnvConfig(kEnv)).length_m;
  REQUIRE(own_reference > (own->goal() - own->start()).norm());
  double ratio = 0;
  int successes = 0;
  for (const hybrid::EpisodeInfo& e : whole.runs[1].eval.episodes) {
    CHECK(Eigen::Vector3d(e.goal[0], e.goal[1], e.goal[2]) == Eigen::Vector3d(50, 50, 12));
    CHECK(Eigen::Vector3d(e.start[0], e.start[1], e.start[2]) == paper->start());
    CHECK(e.reference_path_length_m == own_reference);
    if (e.outcome == hybrid::Outcome::kSuccess) {
      ratio += e.path_length_m / own_reference;
      ++successes;
    }
  }
  for (const hybrid::EpisodeInfo& e : whole.runs[0].eval.episodes) {
    CHECK(Eigen::Vector3d(e.goal[0], e.goal[1], e.goal[2]) == paper->goal());
    CHECK(e.reference_path_length_m == 0.0);  // the bench's one reference applies
  }
  REQUIRE(successes > 0);
  const BenchResult result = WriteBenchResults(whole, dir + "/out");
  CHECK(result.summary["methods"]["own"]["path_length_ratio"].get<double>() ==
        Approx(ratio / successes).epsilon(1e-12));
  double file_ratio = 0;
  int file_successes = 0;
  for (const hybrid::EpisodeInfo& e : whole.runs[0].eval.episodes) {
    if (e.outcome != hybrid::Outcome::kSuccess) continue;
    file_ratio += e.path_length_m / whole.reference_path_length_m;
    ++file_successes;
  }
  if (file_successes > 0) {
    CHECK(result.summary["methods"]["file"]["path_length_ratio"].get<double>() ==
          Approx(file_ratio / file_successes).epsilon(1e-12));
  }
  // The mission is part of the run's fingerprint (another mission: another evaluation).
  const auto& runs = whole.fingerprint["runs"];
  CHECK(runs[0]["fingerprint"].find("mission") == runs[0]["fingerprint"].end());
  CHECK(runs[1]["fingerprint"]["mission"].dump() == R"({"start":null,"goal":[50.0,50.0,12.0]})");
}

TEST_CASE("A bench recording holds a method's own mission as its episodes' scene", "[bench]") {
  const std::string dir = TempDir("bench_mission_record");
  BenchConfig config =
      LoadBenchConfig(WriteBench(dir, 2,
                                 "  - {name: file, controller: straight, env: " + kEnv + "}\n" +
                                     "  - {name: reversed, controller: straight, env: " + kEnv +
                                     ", start: [50, 10, 5], goal: [10, 50, 10]}\n"));
  config.record_episodes = 2;
  RunBenchmark(config, dir + "/out", 2);
  const Recording rec = LoadRecording(dir + "/out/recordings/bench.json");
  CHECK(rec.version == 2);
  REQUIRE(rec.episodes.size() == 4);
  for (int i = 0; i < 2; ++i) {
    CHECK(rec.episodes[i].method == "file");
    CHECK(rec.episodes[i].scene == nullptr);  // the recording's scenario
    CHECK(rec.episodes[2 + i].method == "reversed");
    REQUIRE(rec.episodes[2 + i].scene != nullptr);
    CHECK(rec.episodes[2 + i].scene->start_m == Eigen::Vector3d(50, 10, 5));
    CHECK(rec.episodes[2 + i].scene->goal_m == Eigen::Vector3d(10, 50, 10));
    CHECK(rec.episodes[2 + i].steps.front().position_m == Eigen::Vector3d(50, 10, 5));
  }
  CHECK(rec.episodes[2].scene == rec.episodes[3].scene);  // written once
  CHECK(rec.scenario.start_m == Eigen::Vector3d(10, 10, 5));
}

}  // namespace
}  // namespace uavnav::experiments

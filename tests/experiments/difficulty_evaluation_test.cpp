// Episode difficulty in evaluation, CSV and shards: Evaluate measures every episode at its start
// as geometry::MeasureDifficulty does on the same world, divides the reference the metrics use
// by the straight line, writes the four CSV columns, and a merged set of shards gives the
// unsharded rows byte for byte; a shard row without its difficulty is refused by key.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "test_files.h"
#include "uavnav/experiments/episode_csv.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/experiments/evaluation.h"
#include "uavnav/experiments/shard.h"
#include "uavnav/geometry/episode_difficulty.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/controller_factory.h"

namespace uavnav::experiments {
namespace {

using Json = nlohmann::ordered_json;

// 80 m along x; a sphere cuts the line (chord 2 sqrt(3.3^2 - 2^2) blocked), a box stands 4 m
// off it (counted near, not blocking), two moving spheres of peak speeds 1.0 and 2.4 m/s of
// which each episode flies one (dynamic_count 1).
const char* kScene = R"(
name: difficulty_scene
bounds: {min: [0, 0, 0], max: [100, 100, 30]}
start: [10, 50, 10]
goal: [90, 50, 10]
static_obstacles:
  - {name: ball, shape: sphere, radius: 3, position: [40, 52, 10]}
  - {name: block, shape: box, size: [2, 2, 2], position: [60, 55, 10]}
dynamic_obstacles:
  - name: slow
    shape: sphere
    radius: 1
    trajectory: {type: circular, center: [25, 45, 10], radius: 2, angular_speed: 0.5}
  - name: fast
    shape: sphere
    radius: 1
    trajectory: {type: circular, center: [70, 44, 10], radius: 2, angular_speed: 1.2}
episode: {dynamic_count: 1, random_phase: true}
)";

// The scene written to a fresh folder, a short-episode env and the straight controller.
struct Setup {
  std::string dir, scene;
  std::shared_ptr<const geometry::Scenario> scenario;
  hybrid::EnvConfig env;
  std::unique_ptr<hybrid::Controller> controller;

  explicit Setup(const std::string& name)
      : dir(testing::TempDir(name)), scene(dir + "/scene.yaml") {
    std::ofstream(scene) << kScene;
    scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(scene));
    env.max_steps = 40;
    controller = hybrid::MakeController("straight", "", scenario, &env);
  }
};

TEST_CASE("Evaluate measures each episode as MeasureDifficulty does on its world",
          "[difficulty][evaluation]") {
  const Setup t("difficulty_evaluate");
  const auto& scenario = t.scenario;
  const hybrid::EnvConfig& env = t.env;
  const hybrid::Controller& controller = *t.controller;
  EvaluationConfig config;
  config.episodes = 12;
  config.seed = 300;
  config.threads = 2;
  config.reference_path_length_m = 96.0;
  const EvaluationResult r = Evaluate(scenario, env, controller, config);
  REQUIRE(r.difficulty.size() == 12);
  int fast = 0;
  for (int i = 0; i < config.episodes; ++i) {
    INFO("episode " << i);
    geometry::World world(scenario, env.uav_radius_m);
    world.SetEpisode(geometry::SampleEpisode(*scenario, config.seed + i));
    const geometry::EpisodeDifficulty truth =
        geometry::MeasureDifficulty(world, DifficultySettingsFor(env), 96.0);
    const geometry::EpisodeDifficulty& d = r.difficulty[i];
    CHECK(DifficultyToJson(d) == DifficultyToJson(truth));
    // The closed forms: 80 m, 96 / 80, one chord blocked, two static + one moving near.
    CHECK(d.straight_line_m == Approx(80).epsilon(1e-15));
    CHECK(d.reference_over_straight == Approx(1.2).epsilon(1e-15));
    CHECK(d.blocked_fraction == Approx(2 * std::sqrt(3.3 * 3.3 - 4) / 80).epsilon(1e-9));
    CHECK(d.obstacles_per_100m == Approx(100.0 * 3 / 80).epsilon(1e-12));
    const bool is_fast = world.active().back() == scenario->dynamic_index(1);
    fast += is_fast;
    CHECK(d.speed_over_uav == Approx((is_fast ? 2.4 : 1.0) / 1.5).epsilon(1e-9));
  }
  CHECK(fast > 0);
  CHECK(fast < 12);
  // No reference: NaN.
  config.reference_path_length_m = 0;
  config.episodes = 1;
  CHECK(std::isnan(
      Evaluate(scenario, env, controller, config).difficulty[0].reference_over_straight));
}

TEST_CASE("The episodes CSV ends with the four difficulty columns", "[difficulty][evaluation]") {
  const Setup t("difficulty_csv");
  const std::string& dir = t.dir;
  const auto& scenario = t.scenario;
  const hybrid::EnvConfig& env = t.env;
  const hybrid::Controller& controller = *t.controller;
  EvaluationConfig config;
  config.episodes = 3;
  config.seed = 10;
  config.reference_path_length_m = 100.0;
  const EvaluationResult r = Evaluate(scenario, env, controller, config);
  WriteEpisodesCsv(dir + "/episodes.csv", "hybrid/straight", r);
  const auto lines = testing::Lines(dir + "/episodes.csv");
  REQUIRE(lines.size() == 4);
  const std::string tail =
      ",obstacles_per_100m,reference_over_straight,blocked_fraction,speed_over_uav";
  CHECK(lines[0].size() > tail.size());
  CHECK(lines[0].substr(lines[0].size() - tail.size()) == tail);
  for (int i = 0; i < 3; ++i) {
    char expected[160];
    std::snprintf(expected, sizeof(expected), ",%.6g,%.6g,%.6g,%.6g",
                  r.difficulty[i].obstacles_per_100m, r.difficulty[i].reference_over_straight,
                  r.difficulty[i].blocked_fraction, r.difficulty[i].speed_over_uav);
    const std::string row = lines[i + 1];
    CHECK(row.substr(row.size() - std::string(expected).size()) == expected);
    CHECK(row.find(",1.25,") != std::string::npos);  // 100 m over 80 m
  }
}

TEST_CASE("Shards carry the difficulty: merged rows equal the unsharded ones",
          "[difficulty][shard]") {
  const Setup t("difficulty_shards");
  const std::string& dir = t.dir;
  const auto& scenario = t.scenario;
  const hybrid::EnvConfig& env = t.env;
  const hybrid::Controller& controller = *t.controller;
  EvaluationConfig config;
  config.episodes = 7;
  config.seed = 50;
  config.reference_path_length_m = 90.0;
  const EvaluationResult whole = Evaluate(scenario, env, controller, config);
  const Json fingerprint = EvalFingerprint(t.scene, env, "straight", "", config);
  std::vector<EvalShard> shards;
  std::vector<std::string> paths;
  for (int k : {1, 2, 0}) {
    paths.push_back(dir + "/s" + std::to_string(k) + ".json");
    WriteEvalShard(
        EvaluateShard(scenario, env, controller, config, ShardSpec{k, 3}, fingerprint, "m"),
        paths.back());
    shards.push_back(ReadEvalShard(paths.back()));
  }
  const EvaluationResult merged = ToEvaluationResult(MergeEvalShards(shards, paths));
  REQUIRE(merged.difficulty.size() == 7);
  std::string a, b;
  for (int i = 0; i < 7; ++i) {
    a += EpisodeCsvRow("m", whole.episodes[i], whole.difficulty[i]);
    b += EpisodeCsvRow("m", merged.episodes[i], merged.difficulty[i]);
  }
  CHECK(a == b);
  // A row without its difficulty, or with a bad value, names the file and the key.
  Json j = Json::parse(std::ifstream(paths[0]));
  j["episodes"][1].erase("difficulty");
  std::ofstream(dir + "/bad.json") << j.dump();
  REQUIRE_THROWS_WITH(ReadEvalShard(dir + "/bad.json"),
                      dir + "/bad.json: episodes[1].difficulty: missing");
  j = Json::parse(std::ifstream(paths[0]));
  j["episodes"][0]["difficulty"]["blocked_fraction"] = "lots";
  std::ofstream(dir + "/bad2.json") << j.dump();
  REQUIRE_THROWS_WITH(
      ReadEvalShard(dir + "/bad2.json"),
      dir + "/bad2.json: episodes[0].difficulty.blocked_fraction: expected a number, got \"lots\"");
}

}  // namespace
}  // namespace uavnav::experiments

// Recordings: what the evaluation loop records against the env's own statistics and the
// obstacles' true trajectories, the JSON round trip, and every refusal of a bad file.
#include "uavnav/experiments/recording.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>

#include "test_files.h"
#include "uavnav/experiments/evaluation.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/baseline_controllers.h"

namespace uavnav::experiments {
namespace {

std::shared_ptr<const geometry::Scenario> TestScenario() {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/paper_test.yaml"));
}

// Straight flight under the supervisor: takeovers with several maneuvers, seeds 1000000 + i.
EvaluationResult SupervisedStraight(int episodes, int record) {
  EvaluationConfig config;
  config.episodes = episodes;
  config.seed = 1000000;
  config.supervisor = true;
  config.record_episodes = record;
  hybrid::StraightController controller;
  return Evaluate(TestScenario(), hybrid::EnvConfig{}, controller, config);
}

TEST_CASE("The evaluation loop records what the env and supervisor did", "[recording]") {
  const auto scenario = TestScenario();
  const EvaluationResult r = SupervisedStraight(3, 2);
  REQUIRE(r.recordings.size() == 2);
  const hybrid::EnvConfig env;
  for (size_t i = 0; i < r.recordings.size(); ++i) {
    const EpisodeRecording& e = r.recordings[i];
    const hybrid::EpisodeInfo& info = r.episodes[i];
    CHECK(e.seed == 1000000 + i);
    CHECK(e.outcome == info.outcome);
    CHECK(e.episode_return == info.episode_return);
    REQUIRE(e.steps.size() == static_cast<size_t>(info.steps) + 1);
    // Step 0 is the reset state; the last one is where EpisodeInfo says the UAV ended.
    CHECK(e.steps.front().position_m == scenario->start());
    CHECK(e.steps.front().velocity_mps == Eigen::Vector3d::Zero());
    CHECK(e.steps.back().position_m.x() == info.final_position[0]);
    CHECK(e.steps.back().position_m.z() == info.final_position[2]);
    // Supervised steps and takeovers as the env counted them.
    int supervised = 0, takeovers = 0;
    double min_clearance = INFINITY;
    for (size_t k = 0; k < e.steps.size(); ++k) {
      const RecordedStep& s = e.steps[k];
      CHECK(s.time_s == Approx(k * env.dt).margin(1e-9));
      min_clearance = std::min(min_clearance, s.clearance_m);
      if (s.trigger != hybrid::Trigger::kNone) {
        ++supervised;
        takeovers += e.steps[k - 1].trigger == hybrid::Trigger::kNone;
      }
    }
    CHECK(supervised == info.supervised_steps);
    CHECK(takeovers == info.supervisor_interventions);
    CHECK(supervised > 0);
    CHECK(min_clearance == info.min_clearance_m);
    // Moving obstacles: the episode's draw, at their true trajectory positions.
    const geometry::EpisodeSample sample = geometry::SampleEpisode(*scenario, e.seed);
    REQUIRE(e.moving_obstacles.size() == sample.active_dynamic.size());
    geometry::World world(scenario, env.uav_radius_m);
    world.SetEpisode(sample);
    for (size_t k : {size_t{0}, size_t{17}, e.steps.size() - 1}) {
      world.SetTime(e.steps[k].time_s);
      for (size_t b = 0; b < e.moving_obstacles.size(); ++b) {
        CHECK(e.moving_obstacles[b] == scenario->dynamic_index(sample.active_dynamic[b]));
        CHECK((e.steps[k].obstacle_positions_m[b] - world.ObstaclePosition(e.moving_obstacles[b]))
                  .norm() < 1e-12);
      }
    }
  }
  // Recording changes nothing that is measured.
  const EvaluationResult off = SupervisedStraight(3, 0);
  CHECK(off.recordings.empty());
  for (size_t i = 0; i < off.episodes.size(); ++i) {
    CHECK(off.episodes[i].steps == r.episodes[i].steps);
    CHECK(off.episodes[i].episode_return == r.episodes[i].episode_return);
  }
  CHECK(SupervisedStraight(2, 5).recordings.size() == 2);  // capped at the episode count
}

TEST_CASE("A recording survives JSON and a file, rounded to millimetres", "[recording]") {
  const auto scenario = TestScenario();
  const EvaluationResult r = SupervisedStraight(2, 2);
  const planning::Path reference = {{10, 10, 5}, {30.0004, 20, 12.5}, {50, 50, 10}};
  Recording rec = MakeRecording(*scenario, hybrid::EnvConfig{}, reference);
  rec.episodes = r.recordings;
  for (EpisodeRecording& e : rec.episodes) e.method = "hybrid/straight+supervisor";
  const std::string text = ToJson(rec).dump();
  const Recording back = RecordingFromJson(nlohmann::json::parse(text), "mem");
  CHECK(ToJson(back).dump() == text);

  REQUIRE(back.scenario.obstacles.size() == scenario->obstacles().size());
  for (size_t i = 0; i < back.scenario.obstacles.size(); ++i) {
    const geometry::Obstacle& o = scenario->obstacles()[i];
    CHECK(back.scenario.obstacles[i].name == o.name);
    CHECK(back.scenario.obstacles[i].shape.type == o.shape.type);
    CHECK(back.scenario.obstacles[i].dynamic == o.dynamic);
    CHECK(back.scenario.obstacles[i].rotation.toRotationMatrix().isApprox(o.rotation, 1e-5));
    if (o.dynamic) CHECK(back.scenario.obstacles[i].path_m.size() == 64);
  }
  CHECK(back.reference_path_m[1].x() == 30.0);  // millimetres
  CHECK(back.uav_radius_m == 0.3);
  REQUIRE(back.episodes.size() == 2);
  for (size_t i = 0; i < back.episodes.size(); ++i) {
    const EpisodeRecording& a = rec.episodes[i];
    const EpisodeRecording& b = back.episodes[i];
    CHECK(b.method == a.method);
    CHECK(b.seed == a.seed);
    CHECK(b.outcome == a.outcome);
    REQUIRE(b.steps.size() == a.steps.size());
    for (size_t k = 0; k < a.steps.size(); ++k) {
      CHECK((b.steps[k].position_m - a.steps[k].position_m).cwiseAbs().maxCoeff() <=
            0.0005 + 1e-12);
      CHECK((b.steps[k].velocity_mps - a.steps[k].velocity_mps).cwiseAbs().maxCoeff() <=
            0.0005 + 1e-12);
      CHECK(std::abs(b.steps[k].clearance_m - a.steps[k].clearance_m) <= 0.0005 + 1e-12);
      CHECK(b.steps[k].trigger == a.steps[k].trigger);
      if (a.steps[k].trigger != hybrid::Trigger::kNone)
        CHECK(b.steps[k].maneuver == a.steps[k].maneuver);
      REQUIRE(b.steps[k].obstacle_positions_m.size() == a.steps[k].obstacle_positions_m.size());
    }
  }
  const std::string path = testing::TempDir("recording") + "/rec.json";
  SaveRecording(back, path);
  CHECK(ToJson(LoadRecording(path)).dump() == text);
}

TEST_CASE("No active obstacle: clearance is written as null and read back as +inf", "[recording]") {
  Recording rec;
  rec.scenario.name = "empty";
  EpisodeRecording e;
  e.method = "m";
  e.outcome = hybrid::Outcome::kTimeout;
  e.steps.resize(2);
  e.steps[0].clearance_m = INFINITY;
  e.steps[1].clearance_m = 1.25;
  rec.episodes.push_back(e);
  const nlohmann::ordered_json j = ToJson(rec);
  CHECK(j["episodes"][0]["c"].dump() == "[null,1250]");
  const Recording back = RecordingFromJson(nlohmann::json::parse(j.dump()), "mem");
  CHECK(std::isinf(back.episodes[0].steps[0].clearance_m));
  CHECK(back.episodes[0].steps[1].clearance_m == 1.25);
}

// A valid one-episode recording, as JSON to break.
nlohmann::json Valid() {
  Recording rec = MakeRecording(*TestScenario(), hybrid::EnvConfig{}, {});
  EpisodeRecording e;
  e.method = "m";
  e.outcome = hybrid::Outcome::kSuccess;
  e.moving_obstacles = {5, 6};
  e.steps.resize(3);
  for (RecordedStep& s : e.steps) s.obstacle_positions_m.assign(2, Eigen::Vector3d(1, 2, 3));
  e.steps[1].trigger = hybrid::Trigger::kClearance;
  e.steps[1].maneuver = hybrid::Maneuver::kClimb;
  rec.episodes.push_back(e);
  return nlohmann::json::parse(ToJson(rec).dump());
}

TEST_CASE("Bad recordings are refused naming the key and the problem", "[recording]") {
  REQUIRE_NOTHROW(RecordingFromJson(Valid(), "r.json"));
  auto refuse = [](const std::function<void(nlohmann::json&)>& edit, const std::string& message) {
    nlohmann::json j = Valid();
    edit(j);
    REQUIRE_THROWS_WITH(RecordingFromJson(j, "r.json"), message);
  };
  refuse([](auto& j) { j["version"] = 3; },
         "r.json: version: this build reads versions 1 to 2, got 3");
  refuse([](auto& j) { j["version"] = 0; },
         "r.json: version: this build reads versions 1 to 2, got 0");
  // Found by reading the loader beside tests/fuzz (regressions/recording).
  refuse([](auto& j) { j["version"] = 4294967297; },
         "r.json: version: this build reads versions 1 to 2, got 4294967297");
  refuse([](auto& j) { j["episodes"][0]["steps"] = INT64_MAX; },
         "r.json: episodes[0].steps: must be <= 1000000000, got 9223372036854775807");
  refuse([](auto& j) { j["scenario"]["start"][0] = 9007199254740993; },
         "r.json: scenario.start[0]: out of range (|x| <= 1e15), got 9007199254740993");
  refuse([](auto& j) { j["episodes"][0]["return"] = 1e306; },
         "r.json: episodes[0].return: out of range (|x| <= 1e12), got 1e+306");
  refuse([](auto& j) { j["format"] = "mp4"; },
         "r.json: format: expected 'uavnav-recording', got \"mp4\"");
  refuse([](auto& j) { j.erase("format"); }, "r.json: format: missing");
  refuse([](auto& j) { j = nlohmann::json::array(); },
         "r.json: (top level): expected an object, got []");
  refuse([](auto& j) { j["episodes"][0]["p"].erase(0); },
         "r.json: episodes[0].p: expected 9 entries, got 8");
  refuse([](auto& j) { j["episodes"][0]["t"][1] = 0.5; },
         "r.json: episodes[0].t[1]: expected an integer, got 0.5");
  refuse([](auto& j) { j["episodes"][0]["obstacles"].push_back(1); },
         "r.json: episodes[0].obstacles: expected 18 entries, got 19");
  refuse([](auto& j) { j["episodes"][0]["maneuver"][1] = 9; },
         "r.json: episodes[0].maneuver[1]: expected an integer in [-1, 4], got 9");
  refuse([](auto& j) { j["episodes"][0]["maneuver"][1] = -1; },
         "r.json: episodes[0].maneuver[1]: must be -1 exactly when trigger is 0, got -1 with "
         "trigger 1");
  refuse([](auto& j) { j["episodes"][0]["moving_obstacles"][0] = 13; },
         "r.json: episodes[0].moving_obstacles[0]: expected an integer in [0, 12], got 13");
  refuse(
      [](auto& j) { j["episodes"][0]["outcome"] = "crash"; },
      "r.json: episodes[0].outcome: expected success, collision, timeout or running, got 'crash'");
  refuse([](auto& j) { j["scenario"]["obstacles"][2]["shape"] = "cone"; },
         "r.json: scenario.obstacles[2].shape: expected sphere, box, cylinder, mesh or voxels, got 'cone'");
  refuse([](auto& j) { j["scenario"].erase("uav_radius"); },
         "r.json: scenario.uav_radius: missing");

  const std::string dir = testing::TempDir("recording_bad");
  std::ofstream(dir + "/cut.json") << Valid().dump().substr(0, 100);
  REQUIRE_THROWS_WITH(
      LoadRecording(dir + "/cut.json"),
      Catch::StartsWith(dir +
                        "/cut.json: not a JSON recording: parse error at line 1, column 101"));
  REQUIRE_THROWS_WITH(LoadRecording(dir + "/none.json"), dir + "/none.json: cannot read the file");
  EvaluationConfig config;
  config.record_episodes = -1;
  REQUIRE_THROWS_WITH(config.Validate(), "evaluation: record_episodes: must be >= 0, got -1");
}

}  // namespace
}  // namespace uavnav::experiments

namespace uavnav::experiments {
namespace {

TEST_CASE("With a decision interval, one recorded step per decision at the env's time",
          "[recording]") {
  hybrid::EnvConfig env;
  env.action_repeat = 5;
  EvaluationConfig config;
  config.episodes = 1;
  config.seed = 1000000;
  config.supervisor = true;
  config.record_episodes = 1;
  hybrid::StraightController controller;
  const EvaluationResult r = Evaluate(TestScenario(), env, controller, config);
  const EpisodeRecording& e = r.recordings.at(0);
  REQUIRE(e.steps.size() == static_cast<size_t>(r.episodes[0].steps) + 1);
  // Every decision but the last lasts 5 substeps of 0.1 s (the last may end early).
  for (size_t k = 0; k + 1 < e.steps.size(); ++k)
    CHECK(e.steps[k].time_s == Approx(0.5 * k).margin(1e-9));
  CHECK(e.steps.back().time_s == Approx(r.episodes[0].time_s).margin(1e-9));
  CHECK(e.steps.back().time_s <= 0.5 * (e.steps.size() - 1) + 1e-9);
}

}  // namespace
}  // namespace uavnav::experiments

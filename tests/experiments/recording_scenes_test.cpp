// Recordings of episodes flown in their own scenes (a generator's layouts, another mission):
// each episode's scene against the layout regenerated through the geometry API, the version 2
// round trip, version 1 kept for a fixed scenario, and the refusals of bad scenes.
#include <catch2/catch.hpp>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "test_files.h"
#include "uavnav/experiments/evaluation.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/experiments/reference_path.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/planning/layout_path_check.h"

namespace uavnav::experiments {
namespace {

std::shared_ptr<const geometry::Scenario> Load(const std::string& file) {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR "/configs/scenarios/") + file));
}

// Straight flight, no reference: episodes seed .. seed + episodes - 1, all recorded.
EvaluationResult Straight(const std::shared_ptr<const geometry::Scenario>& scenario, uint64_t seed,
                          int episodes) {
  EvaluationConfig config;
  config.episodes = episodes;
  config.seed = seed;
  config.threads = 2;
  config.record_episodes = episodes;
  hybrid::StraightController controller;
  return Evaluate(scenario, hybrid::EnvConfig{}, controller, config);
}

// Seeds 1000008 .. 1000011 of generated_test (10 episodes a layout): layouts 100000 and 100001.
Recording GeneratedRecording() {
  const auto file = Load("generated_test.yaml");
  Recording rec = MakeRecording(*file, hybrid::EnvConfig{}, {});
  rec.episodes = Straight(file, 1000008, 4).recordings;
  for (EpisodeRecording& e : rec.episodes) e.method = "hybrid/straight";
  return rec;
}

void CheckSameScene(const RecordedScene& a, const geometry::Scenario& layout, double tolerance) {
  CHECK(a.name == layout.name());
  CHECK((a.start_m - layout.start()).cwiseAbs().maxCoeff() <= tolerance);
  CHECK((a.goal_m - layout.goal()).cwiseAbs().maxCoeff() <= tolerance);
  CHECK((a.bounds_max_m - layout.bounds_max()).cwiseAbs().maxCoeff() <= tolerance);
  CHECK(a.min_altitude_m == Approx(layout.min_altitude()).margin(tolerance));
  REQUIRE(a.obstacles.size() == layout.obstacles().size());
  for (size_t i = 0; i < a.obstacles.size(); ++i) {
    const geometry::Obstacle& o = layout.obstacles()[i];
    CHECK(a.obstacles[i].name == o.name);
    CHECK(a.obstacles[i].dynamic == o.dynamic);
    CHECK(a.obstacles[i].shape.type == o.shape.type);
    CHECK((a.obstacles[i].position_m - o.trajectory.Position(0.0)).cwiseAbs().maxCoeff() <=
          tolerance);
  }
}

TEST_CASE("Each episode of a generated suite records the layout its seed flies", "[recording]") {
  const auto file = Load("generated_test.yaml");
  REQUIRE(file->obstacles().empty());  // the file's own scenario has nothing to draw
  const Recording rec = GeneratedRecording();
  REQUIRE(rec.episodes.size() == 4);
  const geometry::LayoutPathCheck check = planning::MakeLayoutPathCheck();
  for (const EpisodeRecording& e : rec.episodes) {
    INFO("seed " << e.seed);
    REQUIRE(e.scene != nullptr);
    const auto layout = geometry::SampleLayout(*file, geometry::LayoutIndex(*file, e.seed), check);
    CheckSameScene(*e.scene, *layout, 0.0);
    // The moving obstacles index the layout's obstacles, where the layout's World has them.
    const geometry::EpisodeSample sample =
        geometry::SampleEpisodeOn(layout, e.seed, geometry::LayoutIndex(*file, e.seed));
    REQUIRE(e.moving_obstacles.size() == sample.active_dynamic.size());
    geometry::World world(layout, hybrid::EnvConfig{}.uav_radius_m);
    world.SetEpisode(sample);
    for (size_t k : {size_t{0}, e.steps.size() - 1}) {
      world.SetTime(e.steps[k].time_s);
      for (size_t b = 0; b < e.moving_obstacles.size(); ++b) {
        CHECK(e.scene->obstacles.at(e.moving_obstacles[b]).dynamic);
        CHECK((e.steps[k].obstacle_positions_m[b] - world.ObstaclePosition(e.moving_obstacles[b]))
                  .norm() < 1e-12);
      }
    }
  }
  // Two seeds of a layout fly its scene; the next layout is another.
  CHECK(rec.episodes[0].scene->name == "generated_test[100000]");
  CHECK(rec.episodes[1].scene->name == "generated_test[100000]");
  CHECK(rec.episodes[2].scene->name == "generated_test[100001]");
}

TEST_CASE("A recording of a generated suite survives JSON and a file as version 2", "[recording]") {
  const auto file = Load("generated_test.yaml");
  const Recording rec = GeneratedRecording();
  const nlohmann::ordered_json j = ToJson(rec);
  CHECK(j["version"] == 2);
  REQUIRE(j["scenes"].size() == 2);  // each layout once
  CHECK(j["scenes"][0]["name"] == "generated_test[100000]");
  std::vector<int> index;
  for (const auto& e : j["episodes"]) index.push_back(e["scene"].get<int>());
  CHECK(index == std::vector<int>{0, 0, 1, 1});
  CHECK(j["scenario"]["obstacles"].empty());

  const std::string text = j.dump();
  const Recording back = RecordingFromJson(nlohmann::json::parse(text), "mem");
  CHECK(back.version == 2);
  CHECK(ToJson(back).dump() == text);
  REQUIRE(back.episodes.size() == 4);
  CHECK(back.episodes[0].scene == back.episodes[1].scene);  // read once, shared
  const geometry::LayoutPathCheck check = planning::MakeLayoutPathCheck();
  for (const EpisodeRecording& e : back.episodes) {
    REQUIRE(e.scene != nullptr);
    CheckSameScene(*e.scene,
                   *geometry::SampleLayout(*file, geometry::LayoutIndex(*file, e.seed), check),
                   0.0005 + 1e-12);  // millimetres
  }
  const std::string path = testing::TempDir("recording_scenes") + "/gen.json";
  SaveRecording(back, path);
  CHECK(ToJson(LoadRecording(path)).dump() == text);
}

// Two threads over `episodes` episodes from `seed`, every one recorded, each layout's own
// reference, the straight flyer in the default env.
EvaluationResult FlyRecordedLayouts(const std::shared_ptr<const geometry::Scenario>& file,
                                    int episodes, uint64_t seed) {
  EvaluationConfig config;
  config.episodes = episodes;
  config.seed = seed;
  config.threads = 2;
  config.record_episodes = episodes;
  config.reference_per_layout = true;
  hybrid::StraightController controller;
  return Evaluate(file, hybrid::EnvConfig{}, controller, config);
}

TEST_CASE("Two threads on one layout: the episodes deferred while the other plans get its reference",
          "[recording]") {
  // Episodes 1000020..1000039 are layouts 100002 and 100003, ten each: with two threads both
  // meet a layout the other is planning (the deferred branch of Evaluate), so every episode and
  // recording must be filled in after the flights, from the plan of its own layout.
  const auto file = Load("generated_test.yaml");
  const hybrid::EnvConfig env;
  const EvaluationResult r = FlyRecordedLayouts(file, 20, 1000020);
  const geometry::LayoutPathCheck check = planning::MakeLayoutPathCheck();
  std::map<uint64_t, planning::PlanResult> plans;  // planned here, not read from the cache
  for (int i = 0; i < 20; ++i) {
    const uint64_t index = geometry::LayoutIndex(*file, r.episodes[i].seed);
    if (!plans.count(index)) {
      plans.emplace(index, PlanReferencePath(geometry::SampleLayout(*file, index, check), env));
    }
    const planning::PlanResult& plan = plans.at(index);
    REQUIRE(plan.solved());
    INFO("episode " << i);
    CHECK(r.episodes[i].reference_path_length_m == plan.length_m);
    CHECK(r.recordings[i].reference_path_m == plan.waypoints);
  }
  CHECK(plans.size() == 2);
}

TEST_CASE("A recorded episode of a layout carries its layout's reference path", "[recording]") {
  const auto file = Load("generated_test.yaml");
  const hybrid::EnvConfig env;
  const EvaluationResult r = FlyRecordedLayouts(file, 2, 1000009);  // layouts 100000, 100001
  Recording rec = MakeRecording(*file, env, {});
  rec.episodes = r.recordings;
  const geometry::LayoutPathCheck check = planning::MakeLayoutPathCheck();
  for (size_t i = 0; i < 2; ++i) {
    const EpisodeRecording& e = rec.episodes[i];
    const auto layout = geometry::SampleLayout(*file, geometry::LayoutIndex(*file, e.seed), check);
    // Planned here again, independently of the evaluation's cache: the same repeatable plan.
    const planning::PlanResult plan = PlanReferencePath(layout, env);
    REQUIRE(plan.solved());
    CHECK(e.reference_path_m == plan.waypoints);
    CHECK(r.episodes[i].reference_path_length_m == plan.length_m);
  }
  CHECK(rec.episodes[0].reference_path_m != rec.episodes[1].reference_path_m);
  const std::string text = ToJson(rec).dump();
  const Recording back = RecordingFromJson(nlohmann::json::parse(text), "mem");
  CHECK(ToJson(back).dump() == text);
  for (size_t i = 0; i < 2; ++i) {
    const planning::Path& a = rec.episodes[i].reference_path_m;
    const planning::Path& b = back.episodes[i].reference_path_m;
    REQUIRE(a.size() == b.size());
    for (size_t k = 0; k < a.size(); ++k)
      CHECK((a[k] - b[k]).cwiseAbs().maxCoeff() <= 0.0005 + 1e-12);
  }
  // An episode of the recording's scenario with a reference of its own needs version 2 too.
  const auto paper = Load("paper_test.yaml");
  Recording fixed = MakeRecording(*paper, env, {});
  fixed.episodes = Straight(paper, 1000000, 1).recordings;
  CHECK(ToJson(fixed)["version"] == 1);
  fixed.episodes[0].reference_path_m = {paper->start(), paper->goal()};
  const nlohmann::ordered_json two = ToJson(fixed);
  CHECK(two["version"] == 2);
  CHECK(two["scenes"].empty());
  CHECK(two["episodes"][0]["scene"] == -1);
  CHECK(two["episodes"][0]["reference_path"].dump() == "[10000,10000,5000,50000,50000,10000]");
}

TEST_CASE("A recording of a fixed scenario stays version 1, as written before scenes existed",
          "[recording]") {
  const auto paper = Load("paper_test.yaml");
  Recording rec = MakeRecording(*paper, hybrid::EnvConfig{}, {});
  rec.episodes = Straight(paper, 1000000, 2).recordings;
  REQUIRE(rec.episodes.at(0).scene != nullptr);  // the recorder saw the scenario itself
  const nlohmann::ordered_json j = ToJson(rec);
  CHECK(j["version"] == 1);
  CHECK(j.find("scenes") == j.end());
  CHECK(j["episodes"][0].find("scene") == j["episodes"][0].end());
  // A scene equal to the scenario (as written) is the scenario; another mission is not.
  rec.episodes[0].scene = std::make_shared<const RecordedScene>(RecordScene(*paper));
  CHECK(ToJson(rec)["version"] == 1);
  rec.episodes[1].scene = std::make_shared<const RecordedScene>(
      RecordScene(paper->WithMission(Eigen::Vector3d(50, 10, 5), Eigen::Vector3d(10, 50, 10))));
  const nlohmann::ordered_json two = ToJson(rec);
  CHECK(two["version"] == 2);
  REQUIRE(two["scenes"].size() == 1);
  CHECK(two["scenes"][0]["start"].dump() == "[50000,10000,5000]");
  CHECK(two["episodes"][0]["scene"] == -1);
  CHECK(two["episodes"][1]["scene"] == 0);

  // The version 1 file of the fuzz corpus (written before scenes existed) loads and writes back
  // to the same keys, in the same order, with the same values.
  const std::string corpus =
      UAVNAV_SOURCE_DIR "/tests/fuzz/corpus/recording/paper_test_straight_3_steps.json";
  std::ifstream in(corpus);
  std::stringstream text;
  text << in.rdbuf();
  const Recording old = LoadRecording(corpus);
  CHECK(old.version == 1);
  CHECK(old.episodes.at(0).scene == nullptr);
  CHECK(ToJson(old).dump() == nlohmann::ordered_json::parse(text.str()).dump());
}

// A valid version 2 recording (one layout, one episode on it), as JSON to break.
nlohmann::json ValidTwo() {
  Recording rec = GeneratedRecording();
  rec.episodes.resize(1);
  return nlohmann::json::parse(ToJson(rec).dump());
}

TEST_CASE("Bad scenes are refused naming the key and the problem", "[recording]") {
  REQUIRE_NOTHROW(RecordingFromJson(ValidTwo(), "r.json"));
  auto refuse = [](const std::function<void(nlohmann::json&)>& edit, const std::string& message) {
    nlohmann::json j = ValidTwo();
    edit(j);
    REQUIRE_THROWS_WITH(RecordingFromJson(j, "r.json"), message);
  };
  const nlohmann::json valid = ValidTwo();
  const size_t n = valid["scenes"][0]["obstacles"].size();
  REQUIRE(n == 12);
  refuse([](auto& j) { j.erase("scenes"); }, "r.json: scenes: missing");
  refuse([](auto& j) { j["scenes"] = 3; }, "r.json: scenes: expected an array, got 3");
  refuse([](auto& j) { j["episodes"][0].erase("scene"); }, "r.json: episodes[0].scene: missing");
  refuse([](auto& j) { j["episodes"][0].erase("reference_path"); },
         "r.json: episodes[0].reference_path: missing");
  refuse(
      [](auto& j) {
        j["episodes"][0]["reference_path"] = {1, 2};
      },
      "r.json: episodes[0].reference_path: expected a multiple of 3 entries, got 2");
  refuse([](auto& j) { j["episodes"][0]["scene"] = 1; },
         "r.json: episodes[0].scene: expected an integer in [-1, 0] (-1: the scenario), got 1");
  refuse([](auto& j) { j["episodes"][0]["scene"] = -2; },
         "r.json: episodes[0].scene: expected an integer in [-1, 0] (-1: the scenario), got -2");
  refuse([](auto& j) { j["episodes"][0]["scene"] = 0.5; },
         "r.json: episodes[0].scene: expected an integer, got 0.5");
  // Moving obstacles index the episode's own scene: 12 obstacles here, none in the scenario.
  refuse([](auto& j) { j["episodes"][0]["moving_obstacles"][0] = 12; },
         "r.json: episodes[0].moving_obstacles[0]: expected an integer in [0, 11], got 12");
  refuse([](auto& j) { j["episodes"][0]["scene"] = -1; },
         "r.json: episodes[0].moving_obstacles[0]: expected an integer in [0, -1], got 5");
  refuse([](auto& j) { j["scenes"][0]["obstacles"][2]["shape"] = "cone"; },
         "r.json: scenes[0].obstacles[2].shape: expected sphere, box, cylinder, mesh or voxels, got 'cone'");
  refuse([](auto& j) { j["scenes"][0].erase("goal"); }, "r.json: scenes[0].goal: missing");
  refuse([](auto& j) { j["scenes"][0]["start"].erase(0); },
         "r.json: scenes[0].start: expected 3 entries, got 2");
  // Version 1 has no scenes: its episodes fly the scenario (keys of version 2 are not read).
  nlohmann::json one = ValidTwo();
  one["version"] = 1;
  REQUIRE_THROWS_WITH(
      RecordingFromJson(one, "r.json"),
      "r.json: episodes[0].moving_obstacles[0]: expected an integer in [0, -1], got 5");
}

}  // namespace
}  // namespace uavnav::experiments

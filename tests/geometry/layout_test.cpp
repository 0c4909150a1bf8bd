// Procedural layouts (geometry/layout.h): determinism, the constraints with the test's own
// distances, export -> load, and every bad generator spec with its keyed message. The path
// check here is a stand-in callback (geometry links no planner); tests/planning/
// layout_path_check_test.cpp flies the shipped generator files with the OMPL check.
#include <atomic>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "layout_checks.h"
#include "test_support.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

// Accepts every candidate and counts the calls.
struct CountingCheck {
  std::shared_ptr<std::atomic<int>> calls = std::make_shared<std::atomic<int>>(0);
  bool operator()(const std::shared_ptr<const Scenario>& candidate, const LayoutConstraints&) const {
    ++*calls;
    // The candidate holds only static obstacles.
    return candidate->num_dynamic() == 0;
  }
};

const char* kGenerator = R"(
name: gen
start: [10, 10, 5]
goal: [50, 50, 10]
episode: {random_phase: true}
layout:
  seed: 3
  episodes_per_layout: 4
  max_attempts: 300
  corridor: {along: [0.2, 0.85], half_width: 6, vertical: [-1, 1]}
  static:
    cylinder: {count: [1, 2], radius: [2.5, 3.0], height: [22, 30], z: [11, 15]}
    box: {count: 2, size_min: [5, 2, 10], size_max: [12, 5, 14], rpy_min: [0, 0, 0],
          rpy_max: [10, 5, 90], z: [5, 7]}
    sphere: {count: 1, radius: [2.5, 3.5]}
  dynamic:
    count: [5, 6]
    shapes:
      sphere: {weight: 3, radius: [1.0, 1.8]}
      cylinder: {radius: [1.0, 1.2], height: [1.5, 2.0]}
      box: {size_min: [1.5, 1.5, 1.5], size_max: [2.2, 2.2, 2.2]}
    trajectories:
      circular: {speed: [0.4, 1.5], radius: [2.0, 3.5], planes: [xy, xz]}
      helix: {speed: [0.4, 1.5], radius: [2.0, 3.0], vertical_amplitude: [1.0, 2.5], vertical_cycles: [1, 2]}
      lissajous: {speed: [0.4, 1.5], amplitude_min: [1.5, 1.5, 0.5], amplitude_max: [3, 3.5, 1.5], max_multiplier: 2}
      asymmetric: {speed: [0.4, 1.5], semi_axis_u: [1.5, 3], semi_axis_v: [2, 3.5], asymmetry: [0.2, 0.6]}
      line_wave: {speed: [0.4, 1.5], length: [8, 18], wave_amplitude: [0.5, 1.2], wave_cycles: [1, 3]}
      vertical: {speed: [0.4, 1.5], amplitude: [2, 3.5]}
  constraints: {cutting_static: 3, dynamic_line_distance: 3, endpoint_clearance: 4,
                safety_distance: 2, uav_radius: 0.3}
)";

std::shared_ptr<const Scenario> Generator(const std::string& text = kGenerator) {
  return std::make_shared<const Scenario>(Scenario::FromYaml(text, "gen.yaml"));
}

TEST_CASE("A generator scenario parses its layout section", "[layout]") {
  const auto gen = Generator();
  REQUIRE(gen->has_layout());
  const LayoutSpec& spec = *gen->layout();
  CHECK(spec.seed == 3);
  CHECK(spec.episodes_per_layout == 4);
  CHECK(spec.static_kinds.size() == 3);
  CHECK(spec.static_kinds[0].size.shape == ShapeType::kSphere);  // fixed order, not file order
  CHECK(spec.static_kinds[2].count.min == 1);
  CHECK(spec.static_kinds[2].count.max == 2);
  CHECK(spec.dynamic_count.min == 5);
  CHECK(spec.trajectories.size() == 6);
  CHECK(spec.constraints.cutting_static == 3);
  CHECK(gen->num_static() == 0);  // no fixed obstacles in this file
  CHECK(LayoutIndex(*gen, 9) == 2);
  CHECK_FALSE(test::LoadShared("configs/scenarios/paper_test.yaml")->has_layout());
}

TEST_CASE("A layout is a function of the layout index alone", "[layout]") {
  const auto gen = Generator();
  CountingCheck check;
  const std::string a = ScenarioToYaml(*SampleLayout(*gen, 7, check));
  const std::string b = ScenarioToYaml(*SampleLayout(*gen, 7, check));
  CHECK(a == b);
  CHECK(*check.calls >= 2);
  CHECK(ScenarioToYaml(*SampleLayout(*gen, 8, check)) != a);
  // Seeds 28..31 fly layout 7 with their own subsets and phases.
  const EpisodeSample e28 = SampleEpisode(*gen, 28, check);
  const EpisodeSample e31 = SampleEpisode(*gen, 31, check);
  CHECK(e28.layout_index == 7);
  CHECK(ScenarioToYaml(*e28.layout) == a);
  CHECK(ScenarioToYaml(*e31.layout) == a);
  CHECK(e28.phase_s != e31.phase_s);
  // Another stream salt gives other layouts.
  const auto other = Generator(test::Edit(kGenerator, "seed: 3", "seed: 4"));
  CHECK(ScenarioToYaml(*SampleLayout(*other, 7, check)) != a);
}

TEST_CASE("Layouts do not depend on the thread count", "[layout]") {
  const auto gen = Generator();
  CountingCheck check;
  constexpr int kLayouts = 24;
  std::vector<std::string> serial(kLayouts), parallel(kLayouts);
  for (int i = 0; i < kLayouts; ++i) serial[i] = ScenarioToYaml(*SampleLayout(*gen, 1000 + i, check));
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < kLayouts; i = next++) {
      parallel[i] = ScenarioToYaml(*SampleLayout(*gen, 1000 + i, check));
    }
  };
  std::thread t1(worker), t2(worker), t3(worker);
  t1.join();
  t2.join();
  t3.join();
  CHECK(serial == parallel);
  CHECK(std::set<std::string>(serial.begin(), serial.end()).size() == kLayouts);
}

TEST_CASE("The generated layouts keep their constraints", "[layout]") {
  const auto gen = Generator();
  CountingCheck check;
  std::set<TrajectoryType> kinds_seen;
  for (uint64_t index = 0; index < 40; ++index) {
    INFO("layout " << index);
    const auto layout = SampleLayout(*gen, index, check);
    CHECK_FALSE(layout->has_layout());
    CHECK(layout->num_static() >= 4);
    CHECK(layout->num_static() <= 5);
    CHECK(layout->num_dynamic() >= 5);
    CHECK(layout->num_dynamic() <= 6);
    for (TrajectoryType k : test::CheckLayoutConstraints(*layout, test::LayoutLimits{})) {
      kinds_seen.insert(k);
    }
  }
  CHECK(kinds_seen.size() == 6);
}

TEST_CASE("Moving-obstacle kinds are dealt in rounds", "[layout]") {
  const auto gen = Generator();
  for (uint64_t index = 0; index < 10; ++index) {
    const auto layout = SampleLayout(*gen, index, CountingCheck{});
    std::set<TrajectoryType> kinds;
    for (int j = 0; j < layout->num_dynamic(); ++j) {
      kinds.insert(layout->obstacles()[layout->dynamic_index(j)].trajectory.params().type);
    }
    // Every kind once before any repeats: 5 obstacles show 5 kinds, 6 show all 6.
    CHECK(static_cast<int>(kinds.size()) == std::min(6, layout->num_dynamic()));
  }
}

TEST_CASE("An exported layout loads back to the same layout and episodes", "[layout]") {
  const auto gen = Generator();
  CountingCheck check;
  for (uint64_t seed : {0ull, 13ull, 4242ull}) {
    const EpisodeSample sample = SampleEpisode(*gen, seed, check);
    const Scenario& layout = *sample.layout;
    const auto loaded = std::make_shared<const Scenario>(
        Scenario::FromYaml(ScenarioToYaml(layout), "exported.yaml"));
    REQUIRE(loaded->obstacles().size() == layout.obstacles().size());
    CHECK(loaded->name() == layout.name());
    CHECK(loaded->start() == layout.start());
    CHECK(loaded->goal() == layout.goal());
    CHECK(loaded->num_static() == layout.num_static());
    for (size_t i = 0; i < layout.obstacles().size(); ++i) {
      const Obstacle& x = layout.obstacles()[i];
      const Obstacle& y = loaded->obstacles()[i];
      INFO(x.name);
      CHECK(x.name == y.name);
      CHECK(x.dynamic == y.dynamic);
      CHECK(x.shape.type == y.shape.type);
      CHECK(x.shape.radius_m == y.shape.radius_m);
      CHECK(x.shape.height_m == y.shape.height_m);
      CHECK(x.shape.box_size_m == y.shape.box_size_m);
      CHECK(x.rotation == y.rotation);  // bit for bit
      CHECK(x.trajectory.period_s() == y.trajectory.period_s());
      for (double t : {0.0, 1.7, 12.25, 40.0}) {
        CHECK(x.trajectory.Position(t) == y.trajectory.Position(t));
      }
    }
    // The exported file flies the same episode for that seed.
    const EpisodeSample again = SampleEpisode(*loaded, seed);
    CHECK(again.active_dynamic == sample.active_dynamic);
    CHECK(again.phase_s == sample.phase_s);
  }
}

TEST_CASE("A World flies a generated layout and refuses a sample of another one", "[layout]") {
  const auto gen = Generator();
  const EpisodeSample sample = SampleEpisode(*gen, 5, CountingCheck{});
  World world(sample.layout, 0.3);
  world.SetEpisode(sample);
  CHECK(world.active().size() == sample.layout->obstacles().size());
  World on_file(gen, 0.3);
  REQUIRE_THROWS_WITH(on_file.SetEpisode(sample),
                      "gen.yaml: episode sample: is for layout 'gen[1]'; build the World on "
                      "sample.layout");
}

TEST_CASE("A fixed scenario's episodes are unchanged by layouts", "[layout]") {
  const auto paper = test::LoadShared("configs/scenarios/paper_test.yaml");
  const EpisodeSample sample = SampleEpisode(*paper, 1000000);
  CHECK(sample.layout == nullptr);
  CHECK(sample.layout_index == 0);
  CHECK(sample.active_dynamic.size() == 7);
  // A fixed scenario exports and loads back too.
  const Scenario loaded = Scenario::FromYaml(ScenarioToYaml(*paper), "paper.yaml");
  const EpisodeSample again = SampleEpisode(loaded, 1000000);
  CHECK(again.active_dynamic == sample.active_dynamic);
  for (size_t j = 0; j < sample.phase_s.size(); ++j) {
    CHECK(again.phase_s[j] == Approx(sample.phase_s[j]).epsilon(1e-15));
  }
}

TEST_CASE("A constraint that cannot be met is an error naming it", "[layout]") {
  CountingCheck check;
  // Five cutting obstacles of at most five, one a sphere far above the segment: never.
  const auto no_cut = Generator(
      test::Edit(test::Edit(test::Edit(kGenerator, "cutting_static: 3", "cutting_static: 5"),
                            "max_attempts: 300", "max_attempts: 20"),
                 "sphere: {count: 1, radius: [2.5, 3.5]}",
                 "sphere: {count: 1, radius: [2.5, 3.5], z: [28, 29]}"));
  REQUIRE_THROWS_WITH(SampleLayout(*no_cut, 0, check),
                      Catch::StartsWith("gen.yaml: layout.constraints.cutting_static: not "
                                        "satisfied within 20 attempts (layout 0; last: "));
  const auto far =
      Generator(test::Edit(kGenerator, "endpoint_clearance: 4", "endpoint_clearance: 40"));
  REQUIRE_THROWS_WITH(SampleLayout(*far, 0, check),
                      Catch::StartsWith("gen.yaml: layout.constraints.endpoint_clearance: not "
                                        "satisfied within 300 attempts"));
  const auto off_line =
      Generator(test::Edit(kGenerator, "dynamic_line_distance: 3", "dynamic_line_distance: 0.01"));
  REQUIRE_THROWS_WITH(SampleLayout(*off_line, 0, check),
                      Catch::StartsWith("gen.yaml: layout.constraints.dynamic_line_distance: not "
                                        "satisfied within 300 attempts"));
  const auto gen = Generator();
  const LayoutPathCheck never = [](const std::shared_ptr<const Scenario>&,
                                   const LayoutConstraints&) { return false; };
  REQUIRE_THROWS_WITH(SampleLayout(*gen, 0, never),
                      "gen.yaml: layout.constraints.path_check: not satisfied within 300 attempts "
                      "(layout 0; last: no path for the UAV sphere at the safety distance past the "
                      "static obstacles); widen the ranges or relax the constraint");
  REQUIRE_THROWS_WITH(SampleLayout(*gen, 0, LayoutPathCheck{}),
                      "gen.yaml: layout.constraints.path_check is on but no path check was given "
                      "(pass planning::MakeLayoutPathCheck(), or set path_check: false)");
  // Without the path check no callback is needed.
  const auto unchecked =
      Generator(test::Edit(kGenerator, "uav_radius: 0.3", "uav_radius: 0.3, path_check: false"));
  CHECK(SampleLayout(*unchecked, 0, LayoutPathCheck{})->num_static() >= 4);
}

TEST_CASE("Every bad generator spec is a keyed error", "[layout]") {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"seed: 3", "seed: -1", "gen.yaml: layout.seed: must be >= 0, got -1"},
      {"episodes_per_layout: 4", "episodes_per_layout: 0",
       "gen.yaml: layout.episodes_per_layout: must be >= 1, got 0"},
      {"max_attempts: 300", "max_attempts: 300\n  colour: red",
       "gen.yaml: layout.colour: unknown key (allowed: area, constraints, corridor, dynamic, "
       "episodes_per_layout, goal, map, max_attempts, mission, seed, start, static)"},
      {"along: [0.2, 0.85]", "along: [0.85, 0.2]",
       "gen.yaml: layout.corridor.along: empty range: min > max, got [0.85, 0.2]"},
      {"along: [0.2, 0.85]", "along: [0.2, 1.5]",
       "gen.yaml: layout.corridor.along: must be within [0, 1], got [0.2, 1.5]"},
      {"along: [0.2, 0.85]", "along: []",
       "gen.yaml: layout.corridor.along: expected a number or a list [min, max], got a list of 0"},
      {"half_width: 6", "half_width: -6", "gen.yaml: layout.corridor.half_width: must be >= 0, got -6"},
      {"cylinder: {count: [1, 2]", "cone: {count: [1, 2]",
       "gen.yaml: layout.static.cone: unknown shape 'cone' (expected sphere, box or cylinder)"},
      {"cylinder: {count: [1, 2]", "cylinder: {count: [2, 1]",
       "gen.yaml: layout.static.cylinder.count: empty range: min > max, got [2, 1]"},
      {"cylinder: {count: [1, 2]", "cylinder: {count: [-1, 2]",
       "gen.yaml: layout.static.cylinder.count: must be >= 0, got -1"},
      {"cylinder: {count: [1, 2]", "cylinder: {count: [1, 2.5]",
       "gen.yaml: layout.static.cylinder.count[1]: expected an integer, got 2.5"},
      {"radius: [2.5, 3.0], height", "radius: [0, 3.0], height",
       "gen.yaml: layout.static.cylinder.radius: must be > 0, got 0"},
      {"height: [22, 30]", "height: [30, 22]",
       "gen.yaml: layout.static.cylinder.height: empty range: min > max, got [30, 22]"},
      {"z: [11, 15]}", "z: [11, 15], colour: red}",
       "gen.yaml: layout.static.cylinder.colour: unknown key (allowed: count, height, per_100m, "
       "radius, rpy_max, rpy_min, z)"},
      {"size_min: [5, 2, 10]", "size_min: [13, 2, 10]",
       "gen.yaml: layout.static.box.size_min: empty range: size_min[0] > size_max[0], got [13, 12]"},
      {"size_min: [5, 2, 10]", "size_min: [-5, 2, 10]",
       "gen.yaml: layout.static.box.size_min[0]: must be > 0, got -5"},
      {"size_min: [5, 2, 10]", "size_min: [5, 2]",
       "gen.yaml: layout.static.box.size_min: expected a list of 3 numbers, got a list of 2"},
      {"rpy_min: [0, 0, 0],", "",
       "gen.yaml: layout.static.box.rpy_min: missing"},
      {"count: [5, 6]", "count: [6, 5]",
       "gen.yaml: layout.dynamic.count: empty range: min > max, got [6, 5]"},
      {"sphere: {weight: 3", "sphere: {weight: 0",
       "gen.yaml: layout.dynamic.shapes.sphere.weight: must be > 0, got 0"},
      {"sphere: {weight: 3", "blob: {weight: 3",
       "gen.yaml: layout.dynamic.shapes.blob: unknown shape 'blob' (expected sphere, box or cylinder)"},
      {"circular: {speed: [0.4, 1.5]", "zigzag: {speed: [0.4, 1.5]",
       "gen.yaml: layout.dynamic.trajectories.zigzag: unknown trajectory type 'zigzag' for a "
       "moving obstacle (expected circular, helix, lissajous, asymmetric, line_wave, vertical)"},
      {"circular: {speed: [0.4, 1.5]", "static: {speed: [0.4, 1.5]",
       "gen.yaml: layout.dynamic.trajectories.static: unknown trajectory type 'static' for a "
       "moving obstacle (expected circular, helix, lissajous, asymmetric, line_wave, vertical)"},
      {"circular: {speed: [0.4, 1.5]", "circular: {speed: [1.5, 0.4]",
       "gen.yaml: layout.dynamic.trajectories.circular.speed: empty range: min > max, got [1.5, 0.4]"},
      {"circular: {speed: [0.4, 1.5]", "circular: {speed: [0, 1.5]",
       "gen.yaml: layout.dynamic.trajectories.circular.speed: must be > 0, got 0"},
      {"planes: [xy, xz]", "planes: [xy, xw]",
       "gen.yaml: layout.dynamic.trajectories.circular.planes[1]: expected xy, xz or yz, got 'xw'"},
      {"asymmetry: [0.2, 0.6]", "asymmetry: [0.2, 1.0]",
       "gen.yaml: layout.dynamic.trajectories.asymmetric.asymmetry: must be in [0, 1), got [0.2, 1]"},
      {"amplitude_max: [3, 3.5, 1.5]", "amplitude_max: [0, 0, 0]",
       "gen.yaml: layout.dynamic.trajectories.lissajous.amplitude_min: empty range: "
       "amplitude_min[0] > amplitude_max[0], got [1.5, 0]"},
      {"length: [8, 18]", "length: [8, 18], speed_max: 2",
       "gen.yaml: layout.dynamic.trajectories.line_wave.speed_max: unknown key (allowed: heading, "
       "length, speed, type, wave_amplitude, wave_cycles)"},
      {"amplitude: [2, 3.5]}", "amplitude: [2, 3.5], radius: 2}",
       "gen.yaml: layout.dynamic.trajectories.vertical.radius: unknown key (allowed: amplitude, "
       "speed, type)"},
      {"cutting_static: 3", "cutting_static: 6",
       "gen.yaml: layout.constraints.cutting_static: must be <= the most static obstacles a layout "
       "can hold (5), got 6"},
      {"endpoint_clearance: 4", "endpoint_clearance: -4",
       "gen.yaml: layout.constraints.endpoint_clearance: must be >= 0, got -4"},
      {"uav_radius: 0.3", "uav_radius: 0.3, path_check: maybe",
       "gen.yaml: layout.constraints.path_check: expected true or false, got 'maybe'"},
      {"episode: {random_phase: true}", "episode: {random_phase: true, dynamic_count: 6}",
       "gen.yaml: episode.dynamic_count: must be in [0, 5], got 6"},
      // Counts that drive work and memory are bounded (a typo is an error, not a hang).
      {"cylinder: {count: [1, 2]", "cylinder: {count: [1, 1000000000]",
       "gen.yaml: layout.static.cylinder.count: must be <= 1000, got 1000000000"},
      {"max_attempts: 300", "max_attempts: 300000000",
       "gen.yaml: layout.max_attempts: must be <= 100000, got 300000000"},
      {"cylinder: {count: [1, 2]", "cylinder: {count: [1, 1e30]",
       "gen.yaml: layout.static.cylinder.count[1]: expected an integer, got 1e30"},
  };
  for (const Case& c : cases) {
    INFO(c.to);
    CHECK_THROWS_WITH(Scenario::FromYaml(test::Edit(kGenerator, c.from, c.to), "gen.yaml"),
                      c.message);
  }
  // A generator with moving obstacles needs their shapes and trajectory kinds.
  const std::string no_kinds = R"(
start: [10, 10, 5]
goal: [50, 50, 10]
layout:
  dynamic: {count: 2, shapes: {sphere: {radius: 1}}, trajectories: {}}
)";
  REQUIRE_THROWS_WITH(Scenario::FromYaml(no_kinds, "k.yaml"),
                      "k.yaml: layout.dynamic.trajectories: must list at least one trajectory type "
                      "(count allows 2)");
  const std::string box_outside = R"(
start: [10, 10, 5]
goal: [50, 50, 10]
layout:
  start: {min: [5, 5, 0], max: [10, 10, 5]}
)";
  REQUIRE_THROWS_WITH(Scenario::FromYaml(box_outside, "b.yaml"),
                      "b.yaml: layout.start.min: outside the bounds (or below min_altitude)");
}

}  // namespace
}  // namespace uavnav::geometry

// Missions and areas in the layout generator (geometry/layout.h: AreaSpec, MissionSpec, counts
// per 100 m): determinism, direction and altitude-change coverage, the distance range, the
// density scaling and every constraint, checked with the test's own distances; the keyed
// errors of the new keys. tests/planning/layout_path_check_test.cpp flies the shipped mission
// suites with the OMPL path check.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "layout_checks.h"
#include "test_support.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {
namespace {

const LayoutPathCheck& kAccept = test::kAcceptAnyPath;

const char* kMissions = R"(
name: missions
bounds: {min: [0, 0, 0], max: [120, 100, 40]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [30, 30, 10]
episode: {random_phase: true}
layout:
  seed: 5
  episodes_per_layout: 10
  max_attempts: 400
  area: {size_min: [40, 30, 20], size_max: [120, 100, 40]}
  mission: {distance: [15, 150], altitude: [2, 30], margin: 5}
  corridor: {along: [0.15, 0.9], half_width: 6, vertical: [-1, 1]}
  static:
    cylinder: {per_100m: [3, 4], radius: [2.0, 3.0], height: [60, 80]}
    sphere: {per_100m: [2, 2], radius: [2.5, 3.5]}
  dynamic:
    per_100m: [10, 12]
    shapes:
      sphere: {radius: [1.0, 1.8]}
    trajectories:
      circular: {speed: [0.4, 1.5], radius: [2.0, 3.5], planes: [xy, xz]}
      vertical: {speed: [0.4, 1.5], amplitude: [2, 3.5]}
  constraints: {cutting_static: 1, dynamic_line_distance: 3, endpoint_clearance: 4,
                safety_distance: 2, uav_radius: 0.3, descent: true, samples_per_period: 400}
)";

std::shared_ptr<const Scenario> Generator(const std::string& text = kMissions) {
  return std::make_shared<const Scenario>(Scenario::FromYaml(text, "missions.yaml"));
}

int CountKind(const Scenario& s, ShapeType shape, bool dynamic) {
  int n = 0;
  for (const Obstacle& o : s.obstacles()) n += o.dynamic == dynamic && o.shape.type == shape;
  return n;
}

TEST_CASE("Missions: the same index gives the same layout, another stream another one",
          "[layout][mission]") {
  const auto gen = Generator();
  for (uint64_t index : {0u, 7u, 123u}) {
    const std::string a = ScenarioToYaml(*SampleLayout(*gen, index, kAccept));
    CHECK(ScenarioToYaml(*SampleLayout(*gen, index, kAccept)) == a);
  }
  const auto other = Generator(test::Edit(kMissions, "seed: 5", "seed: 6"));
  CHECK(SampleLayout(*other, 0, kAccept)->start() != SampleLayout(*gen, 0, kAccept)->start());
}

TEST_CASE("Missions go every way, climb and descend, within the distance range and the area",
          "[layout][mission]") {
  const auto gen = Generator();
  int quadrant[4] = {0, 0, 0, 0};
  int climbs = 0, descents = 0, short_ones = 0, long_ones = 0;
  std::set<double> widths;
  const int n = 300;
  for (int i = 0; i < n; ++i) {
    const auto s = SampleLayout(*gen, static_cast<uint64_t>(i), kAccept);
    INFO("layout " << i);
    const Eigen::Vector3d size = s->bounds_max() - s->bounds_min();
    CHECK(s->bounds_min() == Eigen::Vector3d::Zero());
    CHECK((size.array() >= Eigen::Array3d(40, 30, 20)).all());
    CHECK((size.array() <= Eigen::Array3d(120, 100, 40)).all());
    widths.insert(size.x());
    for (const Eigen::Vector3d& p : {s->start(), s->goal()}) {
      CHECK(p.x() >= 5 - 1e-9);
      CHECK(p.x() <= size.x() - 5 + 1e-9);
      CHECK(p.y() >= 5 - 1e-9);
      CHECK(p.y() <= size.y() - 5 + 1e-9);
      CHECK(p.z() >= 2 - 1e-9);
      CHECK(p.z() <= std::min(30.0, size.z() - 5) + 1e-9);
    }
    const Eigen::Vector3d d = s->goal() - s->start();
    CHECK(d.norm() >= 15 - 1e-9);
    CHECK(d.norm() <= 150 + 1e-9);
    quadrant[(d.x() >= 0 ? 0 : 1) + (d.y() >= 0 ? 0 : 2)]++;
    climbs += d.z() > 1;
    descents += d.z() < -1;
    short_ones += d.norm() < 40;
    long_ones += d.norm() > 80;
  }
  // Every horizontal direction, climbs and descents alike, short and long missions.
  for (int q : quadrant) CHECK(q >= n / 8);
  CHECK(climbs >= n / 4);
  CHECK(descents >= n / 4);
  CHECK(short_ones >= n / 10);
  CHECK(long_ones >= n / 20);
  CHECK(widths.size() == static_cast<size_t>(n));  // areas of different sizes
}

TEST_CASE("Obstacle counts scale with the mission's length", "[layout][mission]") {
  const auto gen = Generator();
  double length_sum = 0, cylinders = 0, spheres = 0, moving = 0;
  for (int i = 0; i < 300; ++i) {
    const auto s = SampleLayout(*gen, static_cast<uint64_t>(i), kAccept);
    const double l = (s->goal() - s->start()).norm();
    INFO("layout " << i << ", " << l << " m");
    // Stochastic rounding: between floor(lo L / 100) and ceil(hi L / 100).
    const int c = CountKind(*s, ShapeType::kCylinder, false);
    const int sp = CountKind(*s, ShapeType::kSphere, false);
    const int m = s->num_dynamic();
    CHECK(c >= std::floor(3 * l / 100));
    CHECK(c <= std::ceil(4 * l / 100));
    CHECK(sp >= std::floor(2 * l / 100));
    CHECK(sp <= std::ceil(2 * l / 100));
    CHECK(m >= std::floor(10 * l / 100));
    CHECK(m <= std::ceil(12 * l / 100));
    length_sum += l, cylinders += c, spheres += sp, moving += m;
  }
  // Unbiased on average: the mean density is the range's middle.
  CHECK(100 * cylinders / length_sum == Approx(3.5).epsilon(0.1));
  CHECK(100 * spheres / length_sum == Approx(2.0).epsilon(0.1));
  CHECK(100 * moving / length_sum == Approx(11.0).epsilon(0.1));
}

TEST_CASE("Mission layouts keep every constraint", "[layout][mission]") {
  const auto gen = Generator();
  test::LayoutLimits limits;
  limits.cutting_static = 1;
  limits.max_bounding_m = 1.8;
  for (uint64_t i = 0; i < 12; ++i) {
    const auto s = SampleLayout(*gen, i * 17, kAccept);
    INFO(s->name());
    test::CheckLayoutConstraints(*s, limits);
  }
}

TEST_CASE("A layout without area or mission keys draws what it drew before", "[layout][mission]") {
  // The shipped generated_test stream: its first layout's start, goal and bounds are the file's.
  const auto gen = test::LoadShared("configs/scenarios/generated_test.yaml");
  const LayoutPathCheck none;
  const std::string text = test::Edit(test::ReadSourceFile("configs/scenarios/generated_test.yaml"),
                                      "path_check: true", "path_check: false");
  const auto unchecked = std::make_shared<const Scenario>(Scenario::FromYaml(text, "g.yaml"));
  const auto s = SampleLayout(*unchecked, 100000, none);
  CHECK(s->bounds_max() == gen->bounds_max());
  CHECK(s->start() == gen->start());
  CHECK(s->goal() == gen->goal());
}

TEST_CASE("Every bad mission or area key is a keyed error", "[layout][mission]") {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"cylinder: {per_100m: [3, 4]", "cylinder: {count: 2, per_100m: [3, 4]",
       "missions.yaml: layout.static.cylinder.count: give count or per_100m, not both"},
      {"cylinder: {per_100m: [3, 4], ", "cylinder: {",
       "missions.yaml: layout.static.cylinder.count: missing (or give per_100m, a density)"},
      {"per_100m: [10, 12]", "per_100m: [-1, 12]",
       "missions.yaml: layout.dynamic.per_100m: must be >= 0, got -1"},
      {"per_100m: [10, 12]", "per_100m: [10, 1e6]",
       "missions.yaml: layout.dynamic.per_100m: must be <= 1000, got 1500000"},
      {"size_max: [120, 100, 40]", "size_max: [130, 100, 40]",
       "missions.yaml: layout.area.size_max: must fit in the file's bounds (size [120, 100] x 40 "
       "m)"},
      {"size_min: [40, 30, 20]", "size_min: [40, 30, 0.2]",
       "missions.yaml: layout.area.size_min: must reach above min_altitude, got height 0.2"},
      {"size_min: [40, 30, 20]", "size_min: [0, 30, 20]",
       "missions.yaml: layout.area.size_min[0]: must be > 0, got 0"},
      {"distance: [15, 150]", "distance: [100, 150]",
       "missions.yaml: layout.mission.distance: the shortest distance (100 m) does not fit in "
       "the smallest area (38.3275 m across: 30 x 20 x 13 m inside the margins)"},
      {"altitude: [2, 30]", "altitude: [0.1, 30]",
       "missions.yaml: layout.mission.altitude: must be >= min_altitude (0.5), got 0.1"},
      {"margin: 5}", "margin: -1}", "missions.yaml: layout.mission.margin: must be >= 0, got -1"},
      {"margin: 5}", "margin: 20}",
       "missions.yaml: layout.mission.margin: leaves no room for start and goal in the smallest "
       "area"},
      {"margin: 5}", "margin: 5, heading: 3}",
       "missions.yaml: layout.mission.heading: unknown key (allowed: altitude, distance, margin)"},
      {"max_attempts: 400", "max_attempts: 400\n  start: {min: [5, 5, 3], max: [9, 9, 7]}",
       "missions.yaml: layout.mission: draws start and goal itself: remove layout.start and "
       "layout.goal"},
      {"descent: true", "descent: 3",
       "missions.yaml: layout.constraints.descent: expected true or false, got '3'"},
  };
  for (const Case& c : cases) {
    INFO(c.to);
    CHECK_THROWS_WITH(Scenario::FromYaml(test::Edit(kMissions, c.from, c.to), "missions.yaml"),
                      c.message);
  }
  // An area without a mission must hold the file's start and goal in its smallest size.
  const std::string fixed =
      test::Edit(kMissions, "  mission: {distance: [15, 150], altitude: [2, 30], margin: 5}\n", "");
  CHECK_NOTHROW(Scenario::FromYaml(fixed, "missions.yaml"));
  CHECK_THROWS_WITH(
      Scenario::FromYaml(test::Edit(fixed, "goal: [30, 30, 10]", "goal: [45, 30, 10]"),
                         "missions.yaml"),
      "missions.yaml: layout.area.size_min: the smallest area must hold the start and the goal (or "
      "give layout.mission)");
}

TEST_CASE("A given start and goal replace a fixed scenario's, checked", "[layout][mission]") {
  const auto paper = test::LoadShared("configs/scenarios/paper_test.yaml");
  const Scenario reversed =
      paper->WithMission(Eigen::Vector3d(50, 10, 5), Eigen::Vector3d(10, 50, 10));
  CHECK(reversed.start() == Eigen::Vector3d(50, 10, 5));
  CHECK(reversed.goal() == Eigen::Vector3d(10, 50, 10));
  CHECK(reversed.obstacles().size() == paper->obstacles().size());
  CHECK(paper->WithMission(std::nullopt, Eigen::Vector3d(10, 50, 10)).start() == paper->start());
  struct Case {
    Eigen::Vector3d point;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{70, 20, 5},
       "command line: --start: outside the bounds [[0, 0, 0], [60, 60, 30]], got [70, 20, 5]"},
      {{30, 55, 0.2}, "command line: --start: below min_altitude (0.5 m), got [30, 55, 0.2]"},
      // pillar_a: radius 3 at (21, 22): its surface is 1 m away.
      {{25, 22, 15},
       "command line: --start: within 4 m of obstacle 'pillar_a' (1 m), got [25, 22, 15]"},
      {{NAN, 1, 1}, "command line: --start: must be finite, got [nan, 1, 1]"},
  };
  for (const Case& c : cases) {
    INFO(c.message);
    CHECK_THROWS_WITH(paper->WithMission(c.point, std::nullopt), c.message);
  }
  // A moving obstacle's whole period counts: "circler" (radius 1.5) circles (27, 25, 6.5) at
  // 2.5 m; its centre passes (27, 27.5, 6.5), so 3 m further out in +y it comes within 1.5 m.
  CHECK_THROWS_WITH(
      paper->WithMission(Eigen::Vector3d(27, 30.5, 6.5), std::nullopt, "UavNavEnv", "start"),
      Catch::StartsWith("UavNavEnv: start: within 4 m of obstacle "));
}

TEST_CASE("A given mission replaces a generator's before sampling", "[layout][mission]") {
  const auto gen = Generator();
  const Eigen::Vector3d start(8, 8, 3), goal(32, 22, 15);
  const Scenario given = gen->WithMission(start, goal);
  for (uint64_t i : {0u, 5u, 9u}) {
    const auto s = SampleLayout(given, i, kAccept);
    CHECK(s->start() == start);
    CHECK(s->goal() == goal);
    // Each layout is built around the given mission (its corridor, its cut obstacles).
    test::LayoutLimits limits;
    limits.cutting_static = 1;
    limits.max_bounding_m = 1.8;
    test::CheckLayoutConstraints(*s, limits);
  }
  // The smallest area (40 x 30 x 20) must hold the given points.
  CHECK_THROWS_WITH(
      gen->WithMission(start, Eigen::Vector3d(45, 22, 15)),
      "command line: --goal: outside the smallest area [[0, 0, 0], [40, 30, 20]], got "
      "[45, 22, 15]");
}

}  // namespace
}  // namespace uavnav::geometry

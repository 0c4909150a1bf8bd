// Scenario loading: the default files, and every kind of bad input with its message.
#include <fstream>

#include <catch2/catch.hpp>

#include "test_support.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {
namespace {

TEST_CASE("The default scenarios load with the paper's counts", "[scenario]") {
  const auto test_scenario = test::LoadShared("configs/scenarios/paper_test.yaml");
  const auto train_scenario = test::LoadShared("configs/scenarios/paper_train.yaml");
  CHECK(test_scenario->num_static() == 5);
  CHECK(test_scenario->num_dynamic() == 8);
  CHECK(test_scenario->active_dynamic_count() == 7);
  CHECK(train_scenario->active_dynamic_count() == 5);
  CHECK(test_scenario->start() == Eigen::Vector3d(10, 10, 5));
  CHECK(test_scenario->goal() == Eigen::Vector3d(50, 50, 10));
  CHECK(test_scenario->bounds_max() == Eigen::Vector3d(60, 60, 30));
  CHECK(test_scenario->min_altitude() == 0.5);
  CHECK(test_scenario->episode().random_phase);
  // Both share the obstacle set.
  REQUIRE(train_scenario->obstacles().size() == test_scenario->obstacles().size());
  for (size_t i = 0; i < test_scenario->obstacles().size(); ++i) {
    CHECK(train_scenario->obstacles()[i].name == test_scenario->obstacles()[i].name);
  }
  // The rpy of block_b (yaw 30 deg) becomes Rz(30 deg).
  const Eigen::Matrix3d r = test_scenario->obstacles()[1].rotation;
  CHECK(r(0, 0) == Approx(std::cos(M_PI / 6)));
  CHECK(r(1, 0) == Approx(std::sin(M_PI / 6)));
}

const char* kValid = R"(
name: t
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: s1, shape: sphere, radius: 2, position: [30, 30, 10]}
dynamic_obstacles:
  - name: d1
    shape: box
    size: [1, 2, 3]
    trajectory: {type: circular, center: [20, 20, 8], radius: 3, angular_speed: 0.3}
)";

// kValid with `from` replaced by `to`.
std::string Edit(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

TEST_CASE("The valid fixture loads", "[scenario]") {
  const Scenario s = Scenario::FromYaml(kValid, "t.yaml");
  CHECK(s.num_static() == 1);
  CHECK(s.num_dynamic() == 1);
  CHECK(s.active_dynamic_count() == 1);
  CHECK(s.obstacles()[1].shape.box_size_m == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("Bad scenario input names file, key and value", "[scenario][errors]") {
  struct Bad {
    std::string from, to, message;
  };
  const std::vector<Bad> cases = {
      {"name: t\n", "name: t\ncolour: red\n", "t.yaml: colour: unknown key"},
      {"radius: 2,", "radius: 2, color: 3,", "static_obstacles[0].color: unknown key"},
      {"radius: 2,", "radius: -1,", "t.yaml: static_obstacles[0].radius: must be > 0, got -1"},
      {"radius: 2,", "radius: 0,", "static_obstacles[0].radius: must be > 0, got 0"},
      {"radius: 2,", "radius: abc,", "static_obstacles[0].radius: expected a number, got 'abc'"},
      {"radius: 2,", "radius: .nan,", "static_obstacles[0].radius: must be finite, got .nan"},
      {"radius: 2,", "radius: .inf,", "static_obstacles[0].radius: must be finite, got .inf"},
      {"size: [1, 2, 3]", "size: [1, 0, 3]", "dynamic_obstacles[0].size[1]: must be > 0, got 0"},
      {"size: [1, 2, 3]", "size: [1, 2]", "dynamic_obstacles[0].size: expected a list of 3 numbers"},
      {"shape: sphere", "shape: torus", "static_obstacles[0].shape: unknown shape 'torus'"},
      {"type: circular", "type: teleport", "dynamic_obstacles[0].trajectory.type: unknown trajectory type 'teleport'"},
      {"radius: 3, angular_speed", "angular_speed", "dynamic_obstacles[0].trajectory.radius: missing"},
      {"angular_speed: 0.3", "angular_speed: 0", "trajectory.angular_speed: must be nonzero"},
      {"goal: [50, 50, 10]\n", "", "t.yaml: goal: missing"},
      {"start: [10, 10, 5]", "start: [10, 10, 50]", "t.yaml: start: outside the bounds, got [10, 10, 50]"},
      {"start: [10, 10, 5]", "start: [10, 10, 0.2]", "start: below min_altitude"},
      {"goal: [50, 50, 10]", "goal: [30, 30, 11]", "t.yaml: goal: inside obstacle 's1', got [30, 30, 11]"},
      {"name: d1", "name: s1", "dynamic_obstacles[0].name: duplicate obstacle name 's1'"},
      {"name: t\n", "name: t\nepisode: {dynamic_count: 3}\n", "episode.dynamic_count: must be in [0, 1], got 3"},
      {"name: t\n", "name: t\nepisode: {random_phase: maybe}\n", "episode.random_phase: expected true or false, got 'maybe'"},
      {"name: t\n", "name: t\nbounds: {min: [0, 0, 0], max: [60, 0, 30]}\n", "bounds.max[1]: must be > bounds.min"},
  };
  for (const Bad& c : cases) {
    INFO(c.to);
    REQUIRE_THROWS_WITH(Scenario::FromYaml(Edit(c.from, c.to), "t.yaml"), Catch::Contains(c.message));
  }
}

TEST_CASE("YAML syntax errors and unreadable files are ConfigErrors", "[scenario][errors]") {
  REQUIRE_THROWS_AS(Scenario::FromYaml("start: [1, 2", "broken.yaml"), ConfigError);
  REQUIRE_THROWS_WITH(Scenario::FromYaml("start: [1, 2", "broken.yaml"),
                      Catch::StartsWith("broken.yaml: YAML syntax error at line"));
  REQUIRE_THROWS_WITH(Scenario::LoadFile("/nonexistent/x.yaml"),
                      Catch::StartsWith("/nonexistent/x.yaml: cannot read file"));
  REQUIRE_THROWS_WITH(Scenario::FromYaml("- 1\n- 2\n", "list.yaml"),
                      Catch::Contains("list.yaml: expected a map"));
}

// Found by tests/fuzz (regressions/scenario): yaml-cpp's bad conversion escaped, and messages
// quoting a line break spanned lines.
TEST_CASE("A list as a key and line breaks in values give one-line ConfigErrors", "[scenario][errors]") {
  REQUIRE_THROWS_WITH(Scenario::FromYaml("{[1, 2]: 3}\n", "k.yaml"),
                      "k.yaml: expected a name as the key, got a list");
  REQUIRE_THROWS_WITH(Scenario::FromYaml("start: [1, 1, 1]\ngoal: [2, 2, 2]\nlayout:\n  static:\n"
                                         "    ? [sphere]\n    : {count: 1}\n",
                                         "k.yaml"),
                      "k.yaml: layout.static: expected a name as the key, got a list");
  REQUIRE_THROWS_WITH(Scenario::FromYaml("\"na\\nme\": 1\n", "n.yaml"),
                      Catch::StartsWith("n.yaml: na\\nme: unknown key (allowed: "));
}

}  // namespace
}  // namespace uavnav::geometry

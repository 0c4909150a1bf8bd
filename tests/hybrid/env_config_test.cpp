// Tests of hybrid::EnvConfig: DESIGN §3 defaults, the shipped files, and every error path.

#include "uavnav/hybrid/env_config.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "uavnav/geometry/config_error.h"

namespace uavnav::hybrid {
namespace {

const std::string kEnvDir = std::string(UAVNAV_SOURCE_DIR) + "/configs/env/";

// Every field equal (the defaults are the DESIGN numbers, checked separately).
void CheckSameAsDefaultsExceptProfile(const EnvConfig& c) {
  const EnvConfig d;
  CHECK(c.dt == d.dt);
  CHECK(c.max_steps == d.max_steps);
  CHECK(c.uav_radius_m == d.uav_radius_m);
  CHECK(c.safety_distance_m == d.safety_distance_m);
  CHECK(c.caution_distance_m == d.caution_distance_m);
  CHECK(c.safety_penalty == d.safety_penalty);
  CHECK(c.contact_penalty == d.contact_penalty);
  CHECK(c.success_radius_m == d.success_radius_m);
  CHECK(c.success_bonus == d.success_bonus);
  CHECK(c.hover_window == d.hover_window);
  CHECK(c.hover_displacement_m == d.hover_displacement_m);
  CHECK(c.hover_penalty == d.hover_penalty);
  CHECK(c.observation == d.observation);
  CHECK(c.sensing_range_m == d.sensing_range_m);
  CHECK(c.ray_range_m == d.ray_range_m);
  CHECK(c.max_horizontal_speed_mps == d.max_horizontal_speed_mps);
  CHECK(c.min_vertical_speed_mps == d.min_vertical_speed_mps);
  CHECK(c.max_vertical_speed_mps == d.max_vertical_speed_mps);
  CHECK(c.max_accel_mps2 == d.max_accel_mps2);
  CHECK(c.emergency_speed_mps == d.emergency_speed_mps);
  CHECK(c.emergency_accel_mps2 == d.emergency_accel_mps2);
}

}  // namespace

TEST_CASE("EnvConfig defaults are the DESIGN §3 numbers", "[env_config]") {
  const EnvConfig c;
  CHECK(c.profile == Profile::kHybrid);
  CHECK(c.dt == 0.1);
  CHECK(c.max_steps == 500);
  CHECK(c.uav_radius_m == 0.3);
  CHECK(c.safety_distance_m == 2.0);
  CHECK(c.caution_distance_m == 3.5);
  CHECK(c.safety_penalty == -20.0);
  CHECK(c.contact_penalty == -200.0);
  CHECK(c.success_radius_m == 1.0);
  CHECK(c.success_bonus == 200.0);
  CHECK(c.hover_window == 20);
  CHECK(c.hover_displacement_m == 0.1);
  CHECK(c.hover_penalty == -10.0);
  CHECK(c.observation == ObservationType::kPaper15);
  CHECK(c.sensing_range_m == 10.0);
  CHECK(c.max_horizontal_speed_mps == 1.5);
  CHECK(c.min_vertical_speed_mps == 0.0);
  CHECK(c.max_vertical_speed_mps == 1.5);
  CHECK(c.max_accel_mps2 == 4.0);
  CHECK(c.emergency_speed_mps == 2.5);
  CHECK(c.emergency_accel_mps2 == 8.0);
  CHECK_NOTHROW(c.Validate());
}

TEST_CASE("the shipped env files load", "[env_config]") {
  const EnvConfig paper = LoadEnvConfig(kEnvDir + "paper.yaml");
  CHECK(paper.profile == Profile::kPaper);
  CheckSameAsDefaultsExceptProfile(paper);
  CHECK(paper.goal_reward == GoalReward::kPerStep);  // the paper's Eq. (9), the default
  const EnvConfig hybrid = LoadEnvConfig(kEnvDir + "hybrid.yaml");
  CHECK(hybrid.profile == Profile::kHybrid);
  CheckSameAsDefaultsExceptProfile(hybrid);
  CHECK(hybrid.goal_reward == GoalReward::kDifference);  // README "Training", change 1
  const EnvConfig extended = LoadEnvConfig(kEnvDir + "hybrid_extended27.yaml");
  CHECK(extended.goal_reward == GoalReward::kDifference);
  CHECK(extended.observation == ObservationType::kExtended27);
}

TEST_CASE("the built-in hybrid env is configs/env/hybrid.yaml, every field", "[env_config]") {
  const auto file = FieldValues(LoadEnvConfig(kEnvDir + "hybrid.yaml"));
  const auto built_in = FieldValues(BuiltInHybridEnvConfig());
  REQUIRE(file.size() == built_in.size());
  for (const auto& [key, value] : file) CHECK(key + ": " + built_in.at(key) == key + ": " + value);
  // Not the plain defaults (which are the paper's reward).
  CHECK(FieldValues(EnvConfig{}) != file);
}

TEST_CASE("keys map one-to-one onto fields; absent keys keep defaults", "[env_config]") {
  const EnvConfig c = EnvConfigFromYaml(
      "profile: paper\nobservation: extended27\ndt: 0.05\nmax_steps: 1000\n"
      "hover_window: 40\ncaution_distance: 4\n",
      "t.yaml");
  CHECK(c.profile == Profile::kPaper);
  CHECK(c.observation == ObservationType::kExtended27);
  CHECK(c.dt == 0.05);
  CHECK(c.max_steps == 1000);
  CHECK(c.hover_window == 40);
  CHECK(c.caution_distance_m == 4.0);
  CHECK(c.safety_distance_m == 2.0);
  // An empty document is all defaults.
  CHECK(EnvConfigFromYaml("", "empty.yaml").max_steps == 500);
}

TEST_CASE("unknown keys are errors naming file and key", "[env_config][errors]") {
  CHECK_THROWS_WITH(EnvConfigFromYaml("dt: 0.1\nsafety_dist: 2\n", "t.yaml"),
                    Catch::StartsWith("t.yaml: safety_dist: unknown key (allowed: action_repeat, caution_distance,"));
  CHECK_THROWS_AS(EnvConfigFromYaml("bogus: 1\n", "t.yaml"), geometry::ConfigError);
}

TEST_CASE("values of the wrong type are errors naming file, key and value",
          "[env_config][errors]") {
  CHECK_THROWS_WITH(EnvConfigFromYaml("dt: fast\n", "t.yaml"),
                    "t.yaml: dt: expected a number, got 'fast'");
  CHECK_THROWS_WITH(EnvConfigFromYaml("dt: [0.1, 0.2]\n", "t.yaml"),
                    "t.yaml: dt: expected a number, got a list");
  CHECK_THROWS_WITH(EnvConfigFromYaml("max_steps: 2.5\n", "t.yaml"),
                    "t.yaml: max_steps: expected an integer, got '2.5'");
  CHECK_THROWS_WITH(EnvConfigFromYaml("hover_window: {a: 1}\n", "t.yaml"),
                    "t.yaml: hover_window: expected an integer, got a map");
  CHECK_THROWS_WITH(EnvConfigFromYaml("goal_reward: once\n", "t.yaml"),
                    Catch::StartsWith("t.yaml: goal_reward:") && Catch::Contains("'once'"));
  CHECK_THROWS_WITH(EnvConfigFromYaml("profile: [paper]\n", "t.yaml"),
                    "t.yaml: profile: must be paper or hybrid, got a list");
  CHECK_THROWS_WITH(EnvConfigFromYaml("safety_penalty: true\n", "t.yaml"),
                    "t.yaml: safety_penalty: expected a number, got 'true'");
}

TEST_CASE("out-of-range values are errors naming file, key and value", "[env_config][errors]") {
  CHECK_THROWS_WITH(EnvConfigFromYaml("dt: -1\n", "t.yaml"), "t.yaml: dt: must be > 0, got -1");
  CHECK_THROWS_WITH(EnvConfigFromYaml("dt: .nan\n", "t.yaml"),
                    "t.yaml: dt: must be finite, got .nan");
  CHECK_THROWS_WITH(EnvConfigFromYaml("max_steps: 0\n", "t.yaml"),
                    "t.yaml: max_steps: must be >= 1, got 0");
  CHECK_THROWS_WITH(EnvConfigFromYaml("profile: quantum\n", "t.yaml"),
                    "t.yaml: profile: must be paper or hybrid, got 'quantum'");
  CHECK_THROWS_WITH(EnvConfigFromYaml("observation: paper16\n", "t.yaml"),
                    "t.yaml: observation: must be one of paper15, extended27, rays, egocentric, egocentric_world, got 'paper16'");
  CHECK_THROWS_WITH(EnvConfigFromYaml("caution_distance: 1.5\n", "t.yaml"),
                    "t.yaml: caution_distance: must be >= safety_distance (2), got 1.5");
  CHECK_THROWS_WITH(EnvConfigFromYaml("contact_penalty: 5\n", "t.yaml"),
                    "t.yaml: contact_penalty: must be <= 0, got 5");
  CHECK_THROWS_WITH(EnvConfigFromYaml("uav_radius: -0.1\n", "t.yaml"),
                    "t.yaml: uav_radius: must be >= 0, got -0.1");
  CHECK_THROWS_WITH(EnvConfigFromYaml("hover_window: 0\n", "t.yaml"),
                    "t.yaml: hover_window: must be in [1, 10000], got 0");
  CHECK_THROWS_WITH(EnvConfigFromYaml("max_vertical_speed: 0\n", "t.yaml"),
                    "t.yaml: max_vertical_speed: must be > 0, got 0");
  // vz at a_z = -1: a descent or zero, never a forced climb (the velocity envelope's rule).
  CHECK_THROWS_WITH(EnvConfigFromYaml("min_vertical_speed: 0.25\n", "t.yaml"),
                    "t.yaml: min_vertical_speed: must be <= 0, got 0.25");
  CHECK_THROWS_WITH(EnvConfigFromYaml("emergency_accel: .inf\n", "t.yaml"),
                    "t.yaml: emergency_accel: must be finite, got .inf");
}

TEST_CASE("Validate names the source and the field", "[env_config][errors]") {
  EnvConfig c;
  c.max_accel_mps2 = 0;
  CHECK_THROWS_WITH(c.Validate("mine"), "mine: max_accel: must be > 0, got 0");
  c = EnvConfig{};
  c.sensing_range_m = -3;
  CHECK_THROWS_WITH(c.Validate(), "EnvConfig: sensing_range: must be > 0, got -3");
  CHECK_THROWS_AS(c.Validate(), geometry::ConfigError);
}

TEST_CASE("bad files: missing, not YAML, not a map", "[env_config][errors]") {
  CHECK_THROWS_WITH(LoadEnvConfig(kEnvDir + "does_not_exist.yaml"),
                    Catch::Contains("does_not_exist.yaml") && Catch::Contains("cannot read file"));
  CHECK_THROWS_WITH(EnvConfigFromYaml("dt: [0.1,\n", "t.yaml"),
                    Catch::StartsWith("t.yaml: YAML syntax error at line 2"));
  CHECK_THROWS_WITH(EnvConfigFromYaml("- 1\n- 2\n", "t.yaml"),
                    "t.yaml: expected a map, got a list");
}

TEST_CASE("profile and observation names round-trip", "[env_config]") {
  for (Profile p : {Profile::kPaper, Profile::kHybrid}) CHECK(ParseProfile(ToString(p)) == p);
  for (ObservationType t :
       {ObservationType::kPaper15, ObservationType::kExtended27, ObservationType::kRays}) {
    CHECK(ParseObservationType(ToString(t)) == t);
  }
  CHECK_THROWS_AS(ParseProfile("Paper"), std::invalid_argument);
}

}  // namespace uavnav::hybrid

// The decision interval (EnvConfig::action_repeat, DESIGN §3): one env step holds the action for
// n physics substeps, and everything safety-related runs at every substep. Expected values are
// derived in the comments (kinematics by hand or by PredictKinematics, the pure function the
// kinematics tests check against closed forms).

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/kinematics.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const geometry::Scenario> Scene(const std::string& start, const std::string& goal,
                                                const std::string& obstacles) {
  const std::string yaml = "name: repeat\nstart: " + start + "\ngoal: " + goal + "\n" + obstacles;
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(yaml, "repeat"));
}

// A sphere of radius 0.5 m crossing (10, 30, 5) in +y at 20 m/s at time t_meet, along a circle
// of 1 km radius (straight to within 1 cm over ±10 m).
std::string FastCrosser(double t_meet) {
  const double big = 1000.0, speed = 20.0, w = speed / big;
  const double theta = kPi / 2 - kPi / 2 + 2 * kPi;  // tangent (−sin θ, cos θ) = +y
  const double cx = 10.0 - big * std::cos(theta), cy = 30.0 - big * std::sin(theta);
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "dynamic_obstacles:\n  - {name: crosser, shape: sphere, radius: 0.5, trajectory: "
                "{type: circular, center: [%.17g, %.17g, 5], radius: %.17g, angular_speed: %.17g, "
                "phase: %.17g}}\n",
                cx, cy, big, w, theta / w - t_meet);
  return buffer;
}

const std::string kFar =
    "static_obstacles:\n  - {name: far, shape: sphere, radius: 1, position: [55, 55, 25]}\n";

policy::Action A(float x, float y, float z) {
  policy::Action a(3);
  a << x, y, z;
  return a;
}
const policy::Action kStill = A(0, 0, -1);  // v_cmd = 0

EnvConfig Repeat(int n, double dt, Profile profile = Profile::kHybrid) {
  EnvConfig config;
  config.profile = profile;
  config.dt = dt;
  config.action_repeat = n;
  return config;
}

}  // namespace

TEST_CASE("A decision holds the action for action_repeat physics steps", "[env][repeat]") {
  const auto scene = Scene("[10, 10, 5]", "[50, 50, 10]", kFar);
  UavNavEnv coarse(scene, Repeat(5, 0.1));
  UavNavEnv fine(scene, Repeat(1, 0.1));
  coarse.Reset(3);
  fine.Reset(3);
  const policy::Action a = A(1.0f, 0.5f, 0.2f);
  const policy::StepResult r = coarse.Step(a);
  double fine_progress = 0;
  for (int k = 0; k < 5; ++k) fine_progress += fine.Step(a).reward;

  // Independent truth: five PredictKinematics steps of the same command (acceleration-limited:
  // vx reaches 1.5 m/s after 0.4 s at 4 m/s², so this also covers the ramp).
  UavState expected{Vector3d(10, 10, 5), Vector3d::Zero()};
  const EnvConfig config = Repeat(1, 0.1);
  for (int k = 0; k < 5; ++k) {
    expected = PredictKinematics(expected, ActionToVelocity(config, Vector3f(1.0f, 0.5f, 0.2f)),
                                 KinematicLimits::Policy(config), coarse.flight_volume(), 0.1);
  }
  CHECK(coarse.position().isApprox(expected.position, 1e-12));
  CHECK(coarse.velocity().isApprox(expected.velocity, 1e-12));
  CHECK(coarse.position().isApprox(fine.position(), 1e-12));
  CHECK(coarse.steps() == 1);
  CHECK(coarse.physics_steps() == 5);
  CHECK(coarse.time() == Approx(0.5));
  CHECK(coarse.episode_info().time_s == Approx(0.5));
  CHECK(coarse.episode_info().path_length_m == Approx(fine.episode_info().path_length_m));
  // Far from the goal and the obstacle only R1 is non-zero: it telescopes over the substeps.
  CHECK(r.reward == Approx(fine_progress));
  CHECK(r.reward == Approx((Vector3d(50, 50, 10) - Vector3d(10, 10, 5)).norm() -
                           (Vector3d(50, 50, 10) - expected.position).norm()));
}

TEST_CASE("A contact between two decision instants ends the episode at its substep",
          "[env][repeat]") {
  // The crosser is 4 m from the still UAV at t = 0 (clearance 4 − 0.5 − 0.3 = 3.2 m), on top of
  // it at t = 0.2 s (clearance −0.8 m) and 6 m past it at t = 0.5 s (5.2 m).
  const auto scene = Scene("[10, 30, 5]", "[50, 30, 5]", FastCrosser(0.2));

  UavNavEnv coarse_step(scene, Repeat(1, 0.5));  // one 0.5 s step: the contact goes unseen
  coarse_step.Reset(0);
  coarse_step.Step(kStill);
  CHECK(coarse_step.running());
  CHECK(coarse_step.min_clearance() == Approx(5.2).margin(0.01));
  CHECK(coarse_step.episode_info().min_clearance_m > 2.0);

  UavNavEnv substeps(scene, Repeat(5, 0.1));  // 5 × 0.1 s: seen at the second substep
  substeps.Reset(0);
  const policy::StepResult r = substeps.Step(kStill);
  CHECK(r.terminated);
  CHECK(substeps.episode_info().outcome == Outcome::kCollision);
  CHECK(substeps.physics_steps() == 2);
  CHECK(substeps.time() == Approx(0.2));
  CHECK(substeps.episode_info().min_clearance_m == Approx(-0.8).margin(0.01));
  // R3: substep 1 at clearance 2 − 0.8 = 1.2 m (hybrid: a violation, −20 as a rate: −20 / 5),
  // substep 2 the contact penalty, paid once.
  CHECK(substeps.last_reward_terms().obstacle == Approx(-20.0 / 5 - 200.0));
}

TEST_CASE("Rate terms are means over the substeps, so n × dt pays what one n·dt step pays",
          "[env][repeat]") {
  // Still UAV 3 m from a sphere's surface (caution band: R3 = −2/3) and 2.5 m from the goal
  // (per-step bands: Φ = 10 · 0.5 = 5).
  const auto scene =
      Scene("[10, 30, 5]", "[12.5, 30, 5]",
            "static_obstacles:\n  - {name: s, shape: sphere, radius: 1.7, position: [10, 25, 5]}\n");
  for (const auto& [n, dt] : {std::pair{1, 0.5}, std::pair{5, 0.1}}) {
    INFO("action_repeat " << n << ", dt " << dt);
    EnvConfig config = Repeat(n, dt);
    config.goal_reward = GoalReward::kPerStep;
    UavNavEnv env(scene, config);
    env.Reset(0);
    env.Step(kStill);
    CHECK(env.last_reward_terms().obstacle == Approx(-2.0 / 3.0));
    CHECK(env.last_reward_terms().goal == Approx(5.0));
    CHECK(env.last_reward_terms().progress == Approx(0.0).margin(1e-12));
  }
}

TEST_CASE("max_steps counts decisions, time counts substeps", "[env][repeat]") {
  EnvConfig config = Repeat(5, 0.1);
  config.max_steps = 3;
  UavNavEnv env(Scene("[10, 10, 5]", "[50, 50, 10]", kFar), config);
  env.Reset(0);
  policy::StepResult r;
  for (int k = 0; k < 3; ++k) r = env.Step(kStill);
  CHECK(r.truncated);
  CHECK(env.episode_info().outcome == Outcome::kTimeout);
  CHECK(env.steps() == 3);
  CHECK(env.physics_steps() == 15);
  CHECK(env.episode_info().time_s == Approx(1.5));
}

TEST_CASE("A time budget follows the mission's length", "[env][repeat]") {
  EnvConfig config = Repeat(5, 0.1);  // 0.5 s decisions, 1.5 m/s horizontal
  config.min_vertical_speed_mps = -0.75;
  config.max_vertical_speed_mps = 0.75;
  config.max_steps = 3;
  // Off: the fixed count, whatever the mission.
  CHECK(EpisodeMaxSteps(config, {0, 0, 0}, {3000, 4000, 0}) == 3);
  config.time_budget_factor = 2.0;
  // 5000 m across at 1.5 m/s: 3333.3 s, twice that over 0.5 s decisions = 13333.3 → 13334.
  CHECK(EpisodeMaxSteps(config, {0, 0, 0}, {3000, 4000, 0}) == 13334);
  // A climb that takes longer than the horizontal leg: 30 m at 0.75 m/s = 40 s → 160 decisions.
  CHECK(EpisodeMaxSteps(config, {0, 0, 0}, {30, 0, 30}) == 160);
  CHECK(EpisodeMaxSteps(config, {0, 0, 30}, {30, 0, 0}) == 160);  // and a descent
  // Never below max_steps: a 1 m hop keeps the fixed count.
  CHECK(EpisodeMaxSteps(config, {0, 0, 0}, {1, 0, 0}) == 3);
  // The env times out after the episode's own budget: 40 m at 1.5 m/s is 26.7 s, × 2 / 0.5 s
  // = 106.7 → 107 decisions.
  UavNavEnv env(Scene("[10, 10, 5]", "[50, 10, 5]", kFar), config);
  env.Reset(0);
  CHECK(env.max_steps() == 107);
  policy::StepResult r;
  int steps = 0;
  do {
    r = env.Step(kStill);
    ++steps;
  } while (!r.truncated && !r.terminated);
  CHECK(steps == 107);
  CHECK(env.episode_info().outcome == Outcome::kTimeout);
  CHECK_THROWS_WITH(EnvConfigFromYaml("time_budget_factor: -1\n", "t.yaml"),
                    "t.yaml: time_budget_factor: must be >= 0, got -1");
}

TEST_CASE("The supervisor decides before every substep of a decision", "[env][repeat][supervisor]") {
  const auto scene = Scene("[10, 30, 5]", "[50, 30, 5]", FastCrosser(0.2));

  // Deciding once per 0.5 s step, it sees nothing: clearance 3.2 m now, and the crosser
  // extrapolated 10 m on is 6 m past.
  UavNavEnv coarse(scene, Repeat(1, 0.5));
  SafetySupervisor once{SupervisorConfig{}};
  coarse.Reset(0);
  once.Reset();
  SupervisedStep(coarse, once, kStill);
  CHECK(once.stats().steps == 1);
  CHECK(once.stats().supervised_steps == 0);

  // At 0.1 s substeps the predicted clearance of the next substep (the crosser 2 m away at
  // t = 0.1 s: 1.2 m < 1.6 m) triggers within the first decision.
  UavNavEnv fine(scene, Repeat(5, 0.1));
  SafetySupervisor every{SupervisorConfig{}};
  fine.Reset(0);
  every.Reset();
  SupervisorDecision decision;
  SupervisedStep(fine, every, kStill, &decision);
  CHECK(every.stats().steps == fine.physics_steps());
  CHECK(every.stats().supervised_steps >= 1);
  CHECK(every.stats().interventions >= 1);
  CHECK(decision.supervising());
  CHECK(fine.episode_info().supervised_steps == 1);  // one decision, partly supervised
  CHECK(fine.episode_info().supervisor_interventions == every.stats().interventions);
}

TEST_CASE("action_repeat is validated and recorded in checkpoints", "[env][repeat][config]") {
  CHECK(EnvConfigFromYaml("action_repeat: 5\ndt: 0.1\n", "t.yaml").action_repeat == 5);
  CHECK_THROWS_WITH(EnvConfigFromYaml("action_repeat: 0\n", "t.yaml"),
                    "t.yaml: action_repeat: must be in [1, 1000], got 0");
  CHECK_THROWS_WITH(EnvConfigFromYaml("action_repeat: 1001\n", "t.yaml"),
                    "t.yaml: action_repeat: must be in [1, 1000], got 1001");

  EnvConfig trained = Repeat(5, 0.1, Profile::kPaper);
  trained.min_vertical_speed_mps = -0.75;
  trained.max_vertical_speed_mps = 0.75;
  const policy::Metadata metadata = EnvMetadata(trained, "paper_train");
  EnvConfig applied = ApplyEnvMetadata(EnvConfig{}, metadata);
  CHECK(applied.action_repeat == 5);
  CHECK(applied.dt == 0.1);
  CHECK(applied.profile == Profile::kPaper);
  CHECK(applied.min_vertical_speed_mps == -0.75);
  CHECK(applied.max_vertical_speed_mps == 0.75);
  CHECK(applied.max_horizontal_speed_mps == 1.5);

  // Checkpoints from before the key were trained with one substep per decision.
  policy::Metadata old = metadata;
  old.erase("env.action_repeat");
  old.erase("env.min_vertical_speed");
  const EnvConfig applied_old = ApplyEnvMetadata(Repeat(5, 0.1), old);
  CHECK(applied_old.action_repeat == 1);
  CHECK(applied_old.min_vertical_speed_mps == 0.0);  // the env's own

  policy::Metadata broken = metadata;
  broken["env.action_repeat"] = "2.5";
  CHECK_THROWS_AS(ApplyEnvMetadata(EnvConfig{}, broken), geometry::ConfigError);
  broken["env.action_repeat"] = "five";
  CHECK_THROWS_AS(ApplyEnvMetadata(EnvConfig{}, broken), geometry::ConfigError);
}

}  // namespace uavnav::hybrid
